# The checks the shell tests under tools/ share; source it after `set -u`:
#   . "$(dirname "${BASH_SOURCE[0]}")/testlib.sh"     (from tools/)
# ok/fail count the checks; expect greps a file; finish prints the summary
# and is the script's last command (its status is the test's: 1 on a failure).
failures=0 passed=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { echo "ok: $*"; passed=$((passed + 1)); }
# expect NAME FILE PATTERN: ok when FILE matches the extended regular
# expression PATTERN; otherwise a failure that shows FILE through
# $expect_show (default `head -30`).
expect() {
  if grep -qE -- "$3" "$2"; then ok "$1"; else fail "$1: no match for '$3' in $2:"; ${expect_show:-head -30} "$2"; fi
}
finish() {
  echo "$passed passed, $failures failed"
  [ "$failures" -eq 0 ]
}
