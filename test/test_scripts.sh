#!/usr/bin/env bash
# Every script under scripts/ answers --help with its description (exit 0)
# and refuses an option it does not know with exit status 2 and a message
# that names the option, before it does anything else. New scripts are
# picked up by name; a module that is not run by itself is listed below.
# Usage: test/test_scripts.sh [source root]
set -uo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
modules=" script_args.py trace_table.py "
failures=0
fail() {
  echo "FAIL: $1"
  failures=$((failures + 1))
}
checked=0
for script in "$root"/scripts/*.sh "$root"/scripts/*.py; do
  name=$(basename "$script")
  [[ $modules == *" $name "* ]] && continue
  case $name in
    *.py) run=(/usr/bin/python3 "$script") ;;
    *) run=(bash "$script") ;;
  esac
  checked=$((checked + 1))
  status=0
  out=$(timeout 60 "${run[@]}" --help 2>&1 </dev/null) || status=$?
  [ "$status" -eq 0 ] || fail "$name --help: exit status $status: $out"
  [ "$(wc -w <<<"$out")" -ge 5 ] || fail "$name --help printed no description: '$out'"
  status=0
  out=$(timeout 60 "${run[@]}" --no-such-option 2>&1 </dev/null) || status=$?
  [ "$status" -eq 2 ] || fail "$name --no-such-option: exit status $status, not 2: $out"
  grep -qF -- "--no-such-option" <<<"$out" || fail "$name --no-such-option: the message does not name it: $out"
done
[ "$checked" -ge 10 ] || fail "only $checked scripts found under $root/scripts"
if [ "$failures" -gt 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "ok: $checked scripts answer --help and refuse an unknown option"
