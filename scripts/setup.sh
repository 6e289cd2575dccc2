#!/usr/bin/env bash
# Sets Flax up on a fresh Debian 12 machine: installs the Debian packages it builds with, builds
# the Release binary into build/release/flax, and runs it on the bundled example.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j "$(nproc)" --target flax
echo
echo "== flax plan on the bundled example (data/examples/mazenamo_10x10.pddl)"
build/release/flax plan data/domains/mazenamo.pddl data/examples/mazenamo_10x10.pddl \
  --plan-file build/example.plan
echo
echo "== flax validate: the plan against the full task"
build/release/flax validate data/domains/mazenamo.pddl data/examples/mazenamo_10x10.pddl build/example.plan
echo
# The example is small enough for flax's probe of the full task to solve it; without the probe
# the pruning pipeline itself plans it on a fraction of the objects (docs/methods.md).
echo "== the same without the probe (--probe-nodes 0): the pruning steps, on the GNN's objects"
build/release/flax plan data/domains/mazenamo.pddl data/examples/mazenamo_10x10.pddl \
  --probe-nodes 0 --quiet > /dev/null
