#!/usr/bin/env bash
# The layering check: every room of src/ includes only
#   - headers of its own folder ("search/engines.hpp" from src/search),
#   - headers of an internal room of shared primitives it may use ("base/bucket_queue.hpp"), and
#   - public headers "flax/X.hpp" owned by itself or by a room it may use,
# and every public header includes only public headers of its own room or the rooms below it.
# The compiler already rejects another room's private header (a room's include path holds only
# its own folder); this check covers what the include path cannot: the public headers all sit in
# one include/flax/, and "../" escapes any include path.
# The table (written by CMake from the flax_room() declarations, so the build and this check
# agree) has lines "room NAME USES...", "header FILE ROOM", "internal ROOM", "exception ROOM
# INCLUDE" and "generated DIR" (configure-time headers a room may include by file name).
#
#   check_layering.sh TABLE SOURCE_DIR              exit 0 if clean, 1 with one line per violation
#   check_layering.sh --self-test TABLE SOURCE_DIR  plants violations in a copy; exit 0 if caught
set -euo pipefail

self_test=0
if [ "${1:-}" = "--self-test" ]; then self_test=1; shift; fi
if [ $# -ne 2 ]; then
  echo "usage: check_layering.sh [--self-test] TABLE SOURCE_DIR" >&2
  exit 2
fi
table=$1
source_dir=$2

if [ "$self_test" -eq 1 ]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  cp -r "$source_dir/src" "$source_dir/include" "$work/"
  # One violation of each kind; the check must name every one of them.
  printf '#include "flax/methods.hpp"\n' >> "$work/src/search/search.cpp"          # room above
  printf '#include "../plan/atom_set.hpp"\n' >> "$work/src/ground/ground_task.cpp"  # escapes folder
  printf '#include "plan/atom_set.hpp"\n' >> "$work/src/mazenamo/render.cpp"        # other room
  printf '#include "flax/harness.hpp"\n' >> "$work/include/flax/plan.hpp"             # public, above
  printf '#include "flax/unowned.hpp"\n' >> "$work/src/rules/rules.cpp"              # no owner
  mkdir -p "$work/src/base" && touch "$work/src/base/shared.hpp"
  printf '#include "base/shared.hpp"\n' >> "$work/src/learn/model.cpp"           # base unused
  printf '#include "base/shared.hpp"\n' >> "$work/src/search/search.cpp"         # allowed
  touch "$work/include/flax/unowned.hpp"
  mkdir -p "$work/src/unlisted" && printf '#include "flax/pddl.hpp"\n' > "$work/src/unlisted/a.cpp"
  status=0
  output=$(bash "$0" "$table" "$work" 2>&1) || status=$?
  expected=("src/search/search.cpp:.*flax/methods.hpp"
            "src/ground/ground_task.cpp:.*../plan/atom_set.hpp"
            "src/mazenamo/render.cpp:.*plan/atom_set.hpp"
            "include/flax/plan.hpp:.*flax/harness.hpp"
            "src/rules/rules.cpp:.*flax/unowned.hpp"
            "src/learn/model.cpp:.*base/shared.hpp"
            "src/unlisted: .*not a room")
  missing=0
  for pattern in "${expected[@]}"; do
    if ! grep -q -- "$pattern" <<<"$output"; then
      echo "self-test: the check did not report '$pattern'" >&2
      missing=1
    fi
  done
  if grep -q "src/search/search.cpp:.*base/shared.hpp" <<<"$output"; then
    echo "self-test: the check rejected an allowed include of an internal room" >&2
    missing=1
  fi
  if [ "$status" -ne 1 ] || [ "$missing" -ne 0 ]; then
    echo "self-test: exit $status (expected 1); the check said:" >&2
    echo "$output" >&2
    exit 1
  fi
  echo "self-test: all $((${#expected[@]})) planted violations reported"
  exit 0
fi

declare -A uses owner internal exception
generated_dirs=()
while read -r kind name rest; do
  case "$kind" in
    room) uses[$name]=" $rest " ;;
    header) owner[$name]=$rest ;;
    internal) internal[$name]=1 ;;
    exception) exception["$name $rest"]=1 ;;
    generated) generated_dirs+=("$name") ;;
  esac
done < <(grep -v '^#' "$table")

violations=0
report() {
  echo "$1" >&2
  violations=$((violations + 1))
}

is_generated() {
  local dir
  for dir in "${generated_dirs[@]}"; do
    [ -f "$dir/$1" ] && return 0
  done
  return 1
}

# check_file FILE ROOM OWN_FOLDER: OWN_FOLDER empty for public headers (no private includes).
check_file() {
  local file=$1 room=$2 folder=$3 relative=${1#"$source_dir"/}
  local line number text included header used
  while IFS= read -r line; do
    number=${line%%:*}
    text=${line#*:}
    if [[ "$text" =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*[\"\<]([^\"\>]+)[\"\>] ]]; then
      included=${BASH_REMATCH[1]}
    else
      continue
    fi
    if [[ "$included" == flax/* ]]; then
      header=${included#flax/}
      used=${owner[$header]:-}
      if [ -z "$used" ]; then
        report "$relative:$number: includes $included, which no room owns (declare it with HEADERS in flax_room() in CMakeLists.txt)"
      elif [ "$used" != "$room" ] && [[ "${uses[$room]}" != *" $used "* ]]; then
        report "$relative:$number: includes $included of room '$used', which '$room' may not use (it may use:${uses[$room]% })"
      fi
    elif [[ "$text" =~ \" ]]; then
      if [ -n "${exception["$room $included"]:-}" ]; then continue; fi
      if [ -z "$folder" ]; then
        report "$relative:$number: a public header includes \"$included\"; it may include only flax/ headers"
        continue
      fi
      local first=${included%%/*} rest_path=${included#*/}
      if [[ "$included" == */../* || "$included" == ../* ]]; then
        report "$relative:$number: includes \"$included\", which leaves the room's folder"
      elif [[ "$included" != */* ]]; then
        if [ ! -f "$folder/$included" ] && ! is_generated "$included"; then
          report "$relative:$number: includes \"$included\", which is not in src/$room/"
        fi
      elif [ "$first" = "$room" ]; then
        [ -f "$source_dir/src/$first/$rest_path" ] ||
          report "$relative:$number: includes \"$included\", which does not exist"
      elif [ -n "${internal[$first]:-}" ] && [[ "${uses[$room]}" == *" $first "* ]]; then
        [ -f "$source_dir/src/$first/$rest_path" ] ||
          report "$relative:$number: includes \"$included\", which does not exist"
      else
        report "$relative:$number: includes \"$included\", a private header of another room; a room includes its own folder, the shared primitives of an internal room it may use, and flax/ public headers"
      fi
    fi
  done < <(grep -n -E '^[[:space:]]*#[[:space:]]*include' "$file" || true)
}

for folder in "$source_dir"/src/*/; do
  folder=${folder%/}
  room=$(basename "$folder")
  if [ -z "${uses[$room]+set}" ]; then
    report "src/$room: not a room of the build (add flax_room($room USES ...) to CMakeLists.txt)"
    continue
  fi
  for file in "$folder"/*.cpp "$folder"/*.hpp "$folder"/*.h; do
    [ -f "$file" ] && check_file "$file" "$room" "$folder"
  done
done
for file in "$source_dir"/include/flax/*.hpp; do
  header=$(basename "$file")
  room=${owner[$header]:-}
  if [ -z "$room" ]; then
    report "include/flax/$header: no room owns it (declare it with HEADERS in flax_room() in CMakeLists.txt)"
    continue
  fi
  check_file "$file" "$room" ""
done

if [ "$violations" -ne 0 ]; then
  echo "layering: $violations violation(s); the rooms and what each may use are in docs/modules.md" >&2
  exit 1
fi
echo "layering: every room includes only its own folder and the public headers of the rooms below it"
