#!/usr/bin/env bash
# Trains the shipped MazeNamo importance models with one command: data/models/mazenamo.json
# (seed 0, the default) and data/models/mazenamo_seed1.json, mazenamo_seed2.json (the other
# training seeds of the benchmark, `flax plan --seed S`, `flax bench --seeds 3`).
#
#   scripts/train-default-model.sh [FLAX_BINARY]                # from 200 easy mazes made here
#   SOURCE=reference scripts/train-default-model.sh [FLAX]      # from the reference training set
#   SEEDS="0" scripts/train-default-model.sh                    # only the default model
#
# generated (default): `flax mazenamo generate` with a fixed seed, keeping the first 200 easy
#            10x10 mazes (build/default-model-data/easy), so the project regenerates its own data.
# reference: ../shared/reference/mazenamo/10x10_train (200 tasks).
# Labels: astar-lmcut (the engine of the shipped models, named here because `flax train`'s default
# is now astar-auto, which may pick another optimal plan and so other objects), 120 s per task,
# cached in build/label-cache. 301 epochs per seed.
# Training is deterministic: the same labels give the same model file, byte for byte. (A label
# that timed out on a slower or busier machine may succeed on another and change the set.)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
flax="${1:-$root/build/release/flax}"
source="${SOURCE:-generated}"
domain="$root/data/domains/mazenamo.pddl"
case "$source" in
  reference)
    problems="$root/../shared/reference/mazenamo/10x10_train"
    ;;
  generated)
    data="$root/build/default-model-data"
    "$flax" mazenamo generate --size 10 --count 3000 --seed 20240501 --out "$data" \
      --quota 200,0,0,0 \
      --thresholds 0.3,0.75,5  # the levels of the first calibration, pinned so the set stays put
    problems="$data/easy"
    ;;
  *)
    echo "SOURCE must be 'reference' or 'generated'" >&2
    exit 2
    ;;
esac
for seed in ${SEEDS:-0 1 2}; do
  out="$root/data/models/mazenamo.json"
  [ "$seed" = 0 ] || out="$root/data/models/mazenamo_seed$seed.json"
  "$flax" train --domain "$domain" --problems "$problems" --out "$out" \
    --seed "$seed" --epochs 301 --time-cap 120 --label-engine astar-lmcut \
    --label-cache "$root/build/label-cache"
done
