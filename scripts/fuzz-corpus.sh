#!/usr/bin/env bash
# Seeds the parser fuzzer's corpus with the domains and problems of ../shared. Each seed is a
# domain and a problem joined by a NUL byte, the framing fuzz/pddl_fuzzer.cpp expects.
set -euo pipefail
out=$1
mkdir -p "$out"
shared=$(cd "$(dirname "$0")/../.." && pwd)/shared
i=0
for dom in "$shared"/ipc/*/domain.pddl; do
  dir=$(dirname "$dom")
  for prob in "$dir"/*.pddl; do
    [ "$prob" = "$dom" ] && continue
    { cat "$dom"; printf '\0'; cat "$prob"; } > "$out/seed_ipc_$i"
    i=$((i + 1))
    break
  done
done
for name in mazenamo sokomindplus difficultlogistics; do
  dom="$shared/reference/domains/$name.pddl"
  # awk reads all of its input: head would exit early and kill sort with SIGPIPE under pipefail.
  first=$(find "$shared/reference/$name" -name '*.pddl' | sort | awk 'NR == 1')
  [ -n "$first" ] && { cat "$dom"; printf '\0'; cat "$first"; } > "$out/seed_ref_$name"
done
