#!/usr/bin/env bash
# Seeds the parser fuzzer's corpus: one IPC task per domain and the first task of each reference
# domain, from ../shared where it exists and otherwise from tests/data (its curated copy, in the
# same layout), plus the MazeNamo examples that ship in data/. Each seed is a domain and a problem
# joined by a NUL byte, the framing fuzz/pddl_fuzzer.cpp expects.
set -euo pipefail
out=$1
mkdir -p "$out"
repo=$(cd "$(dirname "$0")/.." && pwd)
material=$(cd "$repo/.." && pwd)/shared
if [ ! -d "$material" ]; then
  echo "fuzz-corpus: ../shared not found ($material); seeding from tests/data and data/" >&2
  material=$repo/tests/data
fi
i=0
for dom in "$material"/ipc/*/domain.pddl; do
  dir=$(dirname "$dom")
  for prob in "$dir"/*.pddl; do
    [ "$prob" = "$dom" ] && continue
    { cat "$dom"; printf '\0'; cat "$prob"; } > "$out/seed_ipc_$i"
    i=$((i + 1))
    break
  done
done
for name in mazenamo sokomindplus difficultlogistics; do
  dom="$material/reference/domains/$name.pddl"
  # awk reads all of its input: head would exit early and kill sort with SIGPIPE under pipefail.
  first=$(find "$material/reference/$name" -name '*.pddl' | sort | awk 'NR == 1')
  [ -n "$first" ] && { cat "$dom"; printf '\0'; cat "$first"; } > "$out/seed_ref_$name"
done
for prob in "$repo"/data/examples/*.pddl; do
  { cat "$repo/data/domains/mazenamo.pddl"; printf '\0'; cat "$prob"; } \
    > "$out/seed_data_$(basename "$prob" .pddl)"
done
count=$(find "$out" -maxdepth 1 -name 'seed_*' | wc -l)
echo "fuzz-corpus: $count seeds in $out" >&2
