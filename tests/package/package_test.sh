#!/usr/bin/env bash
# The package test (ctest: package_consumer). Installs the built tree into a temporary prefix and
# checks what a user of the installed package gets:
#   - the installed `flax` plans the bundled 10x10 maze with the installed model (not the source
#     tree's: with that model broken it must fail and name it), and its plan validates;
#   - a consumer project (tests/package/consumer) configured with find_package(Flax) builds, finds
#     the installed data through $FLAX_DATA_DIR and next to its own prefix, and returns a
#     validated plan; outside any prefix it never falls back to the source tree;
#   - the same program built from `pkg-config --cflags --libs flax` runs the same;
#   - a parent project that add_subdirectory()s the source tree configures with flax::flax and
#     without tests or benchmarks.
#   package_test.sh BUILD_DIR SOURCE_DIR   (CMAKE_COMMAND, FLAX_CXX, FLAX_GENERATOR, FLAX_LAUNCHER
#                                           from ctest's environment)
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: package_test.sh BUILD_DIR SOURCE_DIR" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
cmake=${CMAKE_COMMAND:-cmake}
cxx=${FLAX_CXX:-c++}
generator=${FLAX_GENERATOR:-Ninja}
launcher=()
if [ -n "${FLAX_LAUNCHER:-}" ]; then launcher=("$FLAX_LAUNCHER"); fi
launcher_flag=()
if [ -n "${FLAX_LAUNCHER:-}" ]; then launcher_flag=(-DCMAKE_CXX_COMPILER_LAUNCHER="$FLAX_LAUNCHER"); fi

work=$(mktemp -d "${TMPDIR:-/tmp}/flax-package.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
data=$prefix/share/flax/data
domain=$data/domains/mazenamo.pddl
problem=$data/examples/mazenamo_10x10.pddl
unset FLAX_DATA_DIR

fail() {
  echo "package test: $*" >&2
  exit 1
}
# run_logged LOG COMMAND...: runs quietly, shows the log when it fails.
run_logged() {
  local log=$1
  shift
  if ! "$@" > "$log" 2>&1; then
    cat "$log" >&2
    fail "failed: $*"
  fi
}
step() { echo "== $*"; }

step "install into a temporary prefix"
run_logged "$work/install.log" "$cmake" --install "$build" --prefix "$prefix"
for file in bin/flax include/flax/methods.hpp include/flax/pddl.hpp \
            share/flax/data/models/mazenamo.json share/flax/data/rules/mazenamo_complementary_rules.json \
            share/flax/data/domains/mazenamo.pddl share/flax/data/examples/mazenamo_10x10.pddl; do
  [ -f "$prefix/$file" ] || fail "the install lacks $file"
done
config=$(find "$prefix" -name FlaxConfig.cmake)
[ -n "$config" ] && [ -f "$(dirname "$config")/FlaxConfigVersion.cmake" ] &&
  [ -f "$(dirname "$config")/FlaxTargets.cmake" ] || fail "the install lacks the CMake package"
pc=$(find "$prefix" -name flax.pc)
[ -n "$pc" ] || fail "the install lacks flax.pc"
[ -n "$(find "$prefix" -name 'libflax_pddl.a')" ] || fail "the install lacks the libraries"

step "the installed command plans with the installed model"
(cd "$work" && "$prefix/bin/flax" plan "$domain" "$problem" > plan.txt 2> plan.err) ||
  { cat "$work/plan.err" >&2; fail "installed flax plan failed"; }
run_logged "$work/validate.log" "$prefix/bin/flax" validate "$domain" "$problem" "$work/plan.txt"
model=$data/models/mazenamo.json
cp "$model" "$work/model.json"
echo '{"format": "not a model"}' > "$model"
status=0
(cd "$work" && "$prefix/bin/flax" plan "$domain" "$problem" > /dev/null 2> broken.err) || status=$?
# 33: bad input, the broken model named in the message.
[ "$status" -eq 33 ] && grep -qF "$model" "$work/broken.err" ||
  { cat "$work/broken.err" >&2; fail "the installed flax (exit $status) did not plan with $model"; }
cp "$work/model.json" "$model"

# check_consumer OUTPUT: the consumer's report of a validated plan with the installed model.
check_consumer() {
  grep -qxF "data $model" "$1" || { cat "$1" >&2; fail "the consumer did not use $model"; }
  grep -qE '^plan [1-9][0-9]* cost [1-9][0-9]* valid$' "$1" ||
    { cat "$1" >&2; fail "the consumer printed no validated plan"; }
}

step "a consumer project with find_package(Flax)"
run_logged "$work/configure.log" "$cmake" -S "$source_dir/tests/package/consumer" \
  -B "$work/consumer" -G "$generator" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_COMPILER="$cxx" "${launcher_flag[@]}"
run_logged "$work/build.log" "$cmake" --build "$work/consumer"
FLAX_DATA_DIR=$data "$work/consumer/flax_consumer" "$domain" "$problem" > "$work/consumer.out" ||
  { cat "$work/consumer.out" >&2; fail "the consumer failed with FLAX_DATA_DIR"; }
check_consumer "$work/consumer.out"
cat "$work/consumer.out"
# A program installed into the prefix finds the data next to it.
cp "$work/consumer/flax_consumer" "$prefix/bin/"
"$prefix/bin/flax_consumer" "$domain" "$problem" > "$work/consumer-prefix.out" ||
  { cat "$work/consumer-prefix.out" >&2; fail "the consumer in the prefix found no data"; }
check_consumer "$work/consumer-prefix.out"
# Outside both Flax's build tree and the prefix, the source tree is never a candidate.
"$work/consumer/flax_consumer" "$domain" "$problem" > "$work/consumer-alone.out" 2>&1 || true
if grep -q "^data $source_dir/" "$work/consumer-alone.out"; then
  fail "a program outside the build tree took its data from the source tree"
fi

step "a consumer built with pkg-config"
if command -v pkg-config > /dev/null; then
  read -r -a pc_flags <<< "$(PKG_CONFIG_PATH=$(dirname "$pc") pkg-config --cflags --libs flax)"
  run_logged "$work/pc-build.log" "${launcher[@]}" "$cxx" -std=c++20 -O2 \
    "$source_dir/tests/package/consumer/main.cpp" "${pc_flags[@]}" -o "$work/consumer-pc"
  FLAX_DATA_DIR=$data "$work/consumer-pc" "$domain" "$problem" > "$work/consumer-pc.out" ||
    { cat "$work/consumer-pc.out" >&2; fail "the pkg-config consumer failed"; }
  check_consumer "$work/consumer-pc.out"
else
  echo "skipped: pkg-config is not installed"
fi

step "add_subdirectory: configures as a subproject without tests or benchmarks"
mkdir -p "$work/parent"
cat > "$work/parent/CMakeLists.txt" <<PARENT
cmake_minimum_required(VERSION 3.25)
project(parent LANGUAGES CXX)
add_subdirectory("$source_dir" flax)
if(NOT TARGET flax::flax OR NOT TARGET flax)
  message(FATAL_ERROR "add_subdirectory(flax) gave no flax::flax or flax")
endif()
if(FLAX_TESTS OR FLAX_BENCHMARKS OR FLAX_INSTALL)
  message(FATAL_ERROR "tests, benchmarks or install rules are on in a subproject")
endif()
add_executable(robot "$source_dir/tests/package/consumer/main.cpp")
target_link_libraries(robot PRIVATE flax::flax)
PARENT
run_logged "$work/parent.log" "$cmake" -S "$work/parent" -B "$work/parent-build" -G "$generator" \
  -DCMAKE_CXX_COMPILER="$cxx"
echo "package test: ok"
