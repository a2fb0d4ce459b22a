#!/usr/bin/env bash
# Style checks for coder's C++ sources.
#   scripts/lint.sh                 clang-format check + clang-tidy naming checks
#   scripts/lint.sh --format-only   clang-format check only (runs with every test)
#   scripts/lint.sh --fix           reformat the sources in place
# clang-tidy needs compile_commands.json from a build (make build).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-all}
case $mode in
  -h | --help) sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0 ;;
  all | --format-only | --fix) ;;
  *) echo "lint.sh: unknown option '$mode'" >&2; echo "usage: lint.sh [--format-only | --fix]" >&2; exit 2 ;;
esac

mapfile -t sources < <(git ls-files --cached --others --exclude-standard -- \
  'include/*.h' 'src/*.cpp' 'src/*.h' 'test/*.cpp' 'test/*.h' | while read -r f; do
    [ -f "$f" ] && echo "$f"; done)

if [ "$mode" = "--fix" ]; then
  clang-format -i "${sources[@]}"
  echo "lint: formatted ${#sources[@]} files"
  exit 0
fi

if ! clang-format --dry-run --Werror "${sources[@]}"; then
  echo "lint: the files above are not formatted; run 'make format' (scripts/lint.sh --fix)"
  exit 1
fi
echo "lint: clang-format clean on ${#sources[@]} files"
[ "$mode" = "--format-only" ] && exit 0

db=catkin_ws/build/compile_commands.json
if [ ! -f "$db" ]; then
  echo "lint: $db missing; run 'make build' first"
  exit 1
fi
mapfile -t units < <(printf '%s\n' "${sources[@]}" | grep -E '^src/.*\.cpp$')
clang-tidy -p catkin_ws/build --quiet "${units[@]}"
echo "lint: clang-tidy clean on ${#units[@]} translation units"
