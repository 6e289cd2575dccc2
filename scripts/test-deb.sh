#!/usr/bin/env bash
# The Debian package test: builds flax_<version>_<arch>.deb from a built tree with CPack, installs
# it with dpkg, plans the installed example with the installed command and model, builds and runs
# a program against the installed library and CMake package, and removes the package again (also
# when a step fails). Needs root or sudo, and a tree that `cmake --build` has built.
#   bash scripts/test-deb.sh [BUILD_DIR]   (default build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir=$PWD
build=${1:-build/release}
if [ ! -f "$build/CMakeCache.txt" ]; then
  echo "test-deb: $build is not a configured build tree (configure and build it first)" >&2
  exit 2
fi
build=$(cd "$build" && pwd)
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
if dpkg-query -W -f='${Status}' flax 2>/dev/null | grep -q "install ok installed"; then
  echo "test-deb: a flax package is installed already; remove it first (dpkg -r flax)" >&2
  exit 1
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/flax-deb.XXXXXX")
installed=0
cleanup() {
  if [ "$installed" -eq 1 ]; then
    "${sudo_cmd[@]}" dpkg -r flax > "$work/remove.log" 2>&1 || cat "$work/remove.log" >&2
  fi
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "test-deb: $*" >&2
  exit 1
}
unset FLAX_DATA_DIR

echo "== cpack -G DEB"
cmake --build "$build" > "$work/build.log" 2>&1 || { cat "$work/build.log" >&2; fail "build failed"; }
(cd "$build" && cpack -G DEB > "$work/cpack.log" 2>&1) ||
  { cat "$work/cpack.log" >&2; fail "cpack failed"; }
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")
deb=$build/flax_${version}_$(dpkg --print-architecture).deb
[ -f "$deb" ] || fail "cpack wrote no $deb"
dpkg-deb --contents "$deb" > "$work/contents.txt"
for path in ./usr/bin/flax ./usr/share/flax/data/models/mazenamo.json \
            ./usr/share/flax/data/domains/mazenamo.pddl ./usr/include/flax/methods.hpp \
            /FlaxConfig.cmake /FlaxConfigVersion.cmake /FlaxTargets.cmake /flax.pc /libflax_pddl.a; do
  grep -q -- "$path\$" "$work/contents.txt" || fail "$(basename "$deb") lacks $path"
done
depends=$(dpkg-deb --field "$deb" Depends)
[ -n "$depends" ] || fail "the package declares no Depends"
echo "$(basename "$deb"): Depends: $depends"

echo "== dpkg -i"
installed=1
"${sudo_cmd[@]}" dpkg -i "$deb" > "$work/install.log" 2>&1 ||
  { cat "$work/install.log" >&2; fail "dpkg -i failed"; }

echo "== /usr/bin/flax plan on the installed example"
data=/usr/share/flax/data
domain=$data/domains/mazenamo.pddl
problem=$data/examples/mazenamo_10x10.pddl
(cd "$work" && /usr/bin/flax plan "$domain" "$problem" > plan.txt 2> plan.err) ||
  { cat "$work/plan.err" >&2; fail "/usr/bin/flax plan failed"; }
/usr/bin/flax validate "$domain" "$problem" "$work/plan.txt" > "$work/validate.txt" 2>&1 ||
  { cat "$work/validate.txt" >&2; fail "the installed plan does not validate"; }
echo "plan of $(grep -c '^(' "$work/plan.txt") steps, validated"
# Drawing loads libcairo at run time (src/mazenamo/cairo_runtime.cpp), through the Depends above.
/usr/bin/flax render "$problem" --out "$work/example.png" > "$work/render.log" 2>&1 ||
  { cat "$work/render.log" >&2; fail "/usr/bin/flax render failed"; }
[ "$(head -c 8 "$work/example.png" | od -An -tx1 | tr -d ' ')" = "89504e470d0a1a0a" ] ||
  fail "/usr/bin/flax render wrote no PNG"
echo "$depends" | grep -q "libcairo2" || fail "the package does not depend on libcairo2"
echo "rendered the example with the installed libcairo"
# It must plan with the installed model: the package's files are root's to change here, and the
# model is put back right after.
model=$data/models/mazenamo.json
"${sudo_cmd[@]}" cp "$model" "$work/model.json"
echo '{"format": "not a model"}' | "${sudo_cmd[@]}" tee "$model" > /dev/null
broken=0
(cd "$work" && /usr/bin/flax plan "$domain" "$problem" > /dev/null 2> broken.err) || broken=$?
"${sudo_cmd[@]}" cp "$work/model.json" "$model"
[ "$broken" -eq 33 ] && grep -qF "$model" "$work/broken.err" ||
  { cat "$work/broken.err" >&2; fail "/usr/bin/flax did not plan with the installed model"; }

echo "== a program built against the installed package (find_package(Flax), no FLAX_DATA_DIR)"
generator=$(sed -n 's/^CMAKE_GENERATOR:INTERNAL=//p' "$build/CMakeCache.txt")
cmake -S "$source_dir/tests/package/consumer" -B "$work/consumer" -G "$generator" \
  -DCMAKE_BUILD_TYPE=Release > "$work/consumer.log" 2>&1 &&
  cmake --build "$work/consumer" >> "$work/consumer.log" 2>&1 ||
  { cat "$work/consumer.log" >&2; fail "the consumer did not build against /usr"; }
"$work/consumer/flax_consumer" "$domain" "$problem" > "$work/consumer.out" ||
  { cat "$work/consumer.out" >&2; fail "the consumer failed"; }
grep -qxF "data $model" "$work/consumer.out" && grep -qE '^plan [1-9][0-9]* cost [1-9][0-9]* valid$' \
  "$work/consumer.out" || { cat "$work/consumer.out" >&2; fail "the consumer did not plan with $model"; }
cat "$work/consumer.out"

echo "== dpkg -r"
"${sudo_cmd[@]}" dpkg -r flax > "$work/remove.log" 2>&1 ||
  { cat "$work/remove.log" >&2; fail "dpkg -r failed"; }
installed=0
[ ! -e /usr/bin/flax ] && [ ! -e "$data" ] || fail "dpkg -r left /usr/bin/flax or $data behind"
echo "test-deb: ok"
