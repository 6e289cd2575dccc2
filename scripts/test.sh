#!/usr/bin/env bash
# The whole test suite: a -Werror Release build and its tests, the Debian package installed and
# tried (scripts/test-deb.sh), then one clang build under AddressSanitizer + UndefinedBehavior-
# Sanitizer: a short libFuzzer run on every reader of outside data, and every test again.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc)

echo "== release build and tests"
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j "$jobs"
ctest --test-dir build/release -j "$jobs" --output-on-failure --timeout 600

echo "== Debian package: build, install, plan with the installed model, remove"
bash scripts/test-deb.sh build/release

echo "== sanitizer build: clang, AddressSanitizer + UndefinedBehaviorSanitizer, libFuzzer's counters"
# One build serves the fuzzers and the tests (docs/hardening.md): -O1 with line tables, as
# libFuzzer's documentation advises; stack traces keep file and line.
CXX=clang++ cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" -DFLAX_SANITIZE=ON \
  -DFLAX_FUZZ=ON -DFLAX_BENCHMARKS=OFF >/dev/null
cmake --build build/asan -j "$jobs"

echo "== fuzzing every reader of outside data (libFuzzer)"
rm -rf build/asan/corpus
bash scripts/fuzz-corpus.sh build/asan/corpus
# A fixed mutation seed and run count per target (FLAX_FUZZ_RUNS overrides), capped at
# FLAX_FUZZ_SECONDS: the same tree fuzzes the same inputs on every machine, so this stage passes
# or fails the same way everywhere (a slower machine runs a prefix of the same sequence); the
# long campaigns with random seeds are docs/hardening.md's. The regressions are replayed first. The model seed is the
# 118 KB shipped model, hence its larger -max_len.
mkdir -p build/asan/artifacts
for target in pddl plan rules model map_text map_json stats scene; do
  max_len=65536
  [ "$target" = model ] && max_len=262144
  # The slow targets get fewer runs, so that a faster machine does not go past what passed here.
  runs=20000
  case "$target" in pddl) runs=10000 ;; model) runs=3000 ;; rules) runs=2000 ;; esac
  log=build/asan/$target.fuzz.log
  regressions=()
  [ -d "fuzz/regressions/$target" ] && regressions=("fuzz/regressions/$target")
  if ! build/asan/${target}_fuzzer -seed=1 -runs="${FLAX_FUZZ_RUNS:-$runs}" \
      -max_total_time="${FLAX_FUZZ_SECONDS:-10}" -rss_limit_mb=2048 \
      -max_len=$max_len -timeout=10 -print_final_stats=1 \
      -artifact_prefix="build/asan/artifacts/$target-" "build/asan/corpus/$target" \
      "${regressions[@]}" >"$log" 2>&1; then
    tail -n 40 "$log"
    echo "fuzz target $target failed; the input is in build/asan/artifacts" >&2
    exit 1
  fi
  printf -- '-- %s: %s\n' "$target" \
    "$(grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb)' "$log" | tr '\n' ' ')"
done

echo "== the tests under the sanitizers"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp" \
  ctest --test-dir build/asan -j "$jobs" --output-on-failure --timeout 1200
