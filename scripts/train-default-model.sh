#!/usr/bin/env bash
# Trains the shipped MazeNamo importance model, data/models/mazenamo.json, with one command.
#
#   scripts/train-default-model.sh [FLAX_BINARY]              # from the reference training set
#   SOURCE=generated scripts/train-default-model.sh [FLAX]     # from 200 easy mazes generated here
#
# reference: ../shared/reference/mazenamo/10x10_train (200 tasks), the set the shipped model was
#            trained on.
# generated: `flax mazenamo generate` with a fixed seed, keeping the first 200 easy 10x10 mazes
#            (build/default-model-data/easy), so the project can regenerate its own data.
# Labels: astar-lmcut, 120 s per task, cached in build/label-cache. Seed 0, 301 epochs.
# Training is deterministic: the same labels give the same model file, byte for byte.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
flax="${1:-$root/build/release/flax}"
source="${SOURCE:-reference}"
domain="$root/data/domains/mazenamo.pddl"
case "$source" in
  reference)
    problems="$root/../shared/reference/mazenamo/10x10_train"
    ;;
  generated)
    data="$root/build/default-model-data"
    "$flax" mazenamo generate --size 10 --count 3000 --seed 20240501 --out "$data" \
      --quota 200,0,0,0
    problems="$data/easy"
    ;;
  *)
    echo "SOURCE must be 'reference' or 'generated'" >&2
    exit 2
    ;;
esac
"$flax" train --domain "$domain" --problems "$problems" --out "$root/data/models/mazenamo.json" \
  --seed 0 --epochs 301 --time-cap 120 --label-cache "$root/build/label-cache"
