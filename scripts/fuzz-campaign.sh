#!/usr/bin/env bash
# A fuzz campaign (docs/hardening.md): every target (or those named) for SECONDS each, JOBS at a
# time, from the seed corpus of scripts/fuzz-corpus.sh plus fuzz/regressions, with random
# mutation seeds; the corpus grows in place. Prints one table row per target: executions, final
# coverage (libFuzzer's cov and ft), corpus size, peak memory and the crashes it saved.
#
#   scripts/fuzz-campaign.sh BUILD_DIR SECONDS [JOBS] [TARGET...]
#
# BUILD_DIR holds NAME_fuzzer (build/fuzz, the campaign build, or build/asan, the test command's);
# logs go to BUILD_DIR/campaign/NAME.log; a crash ends that target and leaves its input in
# BUILD_DIR/campaign/crash-NAME-*.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 2 ]; then
  echo "usage: scripts/fuzz-campaign.sh BUILD_DIR SECONDS [JOBS] [TARGET...]" >&2
  exit 2
fi
build=$1
seconds=$2
jobs=${3:-1}
shift $(( $# >= 3 ? 3 : 2 ))
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(pddl plan rules model map_text map_json stats scene)
out=$build/campaign
mkdir -p "$out"
[ -d "$out/corpus" ] || bash scripts/fuzz-corpus.sh "$out/corpus"

run_one() {
  local target=$1 max_len=65536 regressions=()
  [ "$target" = model ] && max_len=262144
  [ -d "fuzz/regressions/$target" ] && regressions=("fuzz/regressions/$target")
  "$build/${target}_fuzzer" -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=$max_len \
    -timeout=10 -print_final_stats=1 -artifact_prefix="$out/crash-$target-" \
    "$out/corpus/$target" "${regressions[@]}" >"$out/$target.log" 2>&1 || true
}

running=0
for target in "${targets[@]}"; do
  [ -x "$build/${target}_fuzzer" ] || { echo "no $build/${target}_fuzzer" >&2; exit 2; }
  echo "$(date +%H:%M:%S) fuzzing $target for ${seconds} s" >&2
  run_one "$target" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n
    running=$((running - 1))
  fi
done
wait

printf '| target | executions | exec/s | cov | ft | corpus | peak RSS MB | crashes |\n'
printf '|---|---:|---:|---:|---:|---:|---:|---:|\n'
for target in "${targets[@]}"; do
  log=$out/$target.log
  stat() { grep -E "^stat::$1:" "$log" | tail -1 | awk '{print $2}'; }
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\).*/\1/p' <<<"$last")
  crashes=$(find "$out" -maxdepth 1 -name "crash-$target-*" | wc -l)
  printf '| %s | %s | %s | %s | %s | %s | %s | %s |\n' "$target" "$(stat number_of_executed_units)" \
    "$(stat average_exec_per_sec)" "${cov:-?}" "${ft:-?}" "${corp:-?}" "$(stat peak_rss_mb)" "$crashes"
done
