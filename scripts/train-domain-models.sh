#!/usr/bin/env bash
# Trains the shipped SokomindPlus and DifficultLogistics importance models with one command:
# data/models/DOMAIN.json (seed 0, the default) and DOMAIN_seed1.json, DOMAIN_seed2.json.
#
#   scripts/train-domain-models.sh [FLAX_BINARY]                      # both domains, cap 20 s
#   DOMAINS=sokomindplus TIME_CAP=120 scripts/train-domain-models.sh  # one domain, longer cap
#   SEEDS="0" scripts/train-domain-models.sh                          # only the default models
#
# Problems: the reference training sets, ../shared/reference/DOMAIN/train (200 tasks each).
# Labels: astar-lmcut (the optimal planner of the shipped models) with TIME_CAP seconds per task, cached in
# build/label-cache (keyed by the domain and problem texts, so a rerun with a longer cap labels
# only the tasks that timed out before). A task that is not labelled within the cap is left out
# of the training set; `flax train` names each one on stderr and counts them in the model's
# provenance (`skipped_tasks`). The first run of these models is described in docs/status.md.
# Training itself is deterministic: the same labels give the same model file, byte for byte.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
flax="$(realpath "${1:-$root/build/release/flax}")"
# Relative paths from the repository root, so that the models' provenance names no machine.
cd "$root"
cap="${TIME_CAP:-20}"
threads="${THREADS:-2}"
for domain in ${DOMAINS:-sokomindplus difficultlogistics}; do
  problems="../shared/reference/$domain/train"
  if [ ! -d "$problems" ]; then
    echo "no training set at $problems (the reference material)" >&2
    exit 2
  fi
  for seed in ${SEEDS:-0 1 2}; do
    out="data/models/$domain.json"
    [ "$seed" = 0 ] || out="data/models/${domain}_seed$seed.json"
    "$flax" train --domain "data/domains/$domain.pddl" --problems "$problems" \
      --out "$out" --seed "$seed" --epochs 301 --time-cap "$cap" --threads "$threads" \
      --label-engine astar-lmcut --label-cache build/label-cache
  done
done
