#!/bin/sh
# `sdg verify` on the files in testdata/: a bad mesh NAME.off/.obj must exit 1 and
# report exactly the "check count" lines of NAME.expected; a good mesh (whose
# NAME.expected holds a component summary line) must exit 0 and print that
# line. Unreadable input and bad bounds must exit 2.
# usage: cli_test.sh SDG TESTDATA_DIR
sdg=$1
dir=$2
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
for mesh in "$dir"/*.off "$dir"/*.obj; do
  name=${mesh%.*}
  out=$("$sdg" verify "$mesh")
  status=$?
  if grep -q '^component' "$name.expected"; then
    [ $status -eq 0 ] || fail "$mesh: exit $status, expected 0"
    echo "$out" | grep -qxF "  $(cat "$name.expected")" || fail "$mesh: missing '$(cat "$name.expected")'"
  else
    [ $status -eq 1 ] || fail "$mesh: exit $status, expected 1"
    reported=$(echo "$out" | sed -n 's/^  \([a-z_]*\): \([0-9]*\).*/\1 \2/p')
    [ "$reported" = "$(cat "$name.expected")" ] || fail "$mesh: reported '$reported', expected '$(cat "$name.expected")'"
  fi
done
"$sdg" verify "$dir/forced_thin.off" --allow-forced-thin | grep -qx 'allowed (--allow-forced-thin) thin_triangle_forced: 2.*' ||
  fail "forced_thin.off with --allow-forced-thin: expected exit 0 and the allowed line"
"$sdg" verify "$dir/thin_triangle.off" --allow-forced-thin >/dev/null; [ $? -eq 1 ] || fail "thin_triangle.off: unforced, expected exit 1 with --allow-forced-thin"
"$sdg" verify "$dir/does-not-exist.off" 2>/dev/null; [ $? -eq 2 ] || fail "missing file: expected exit 2"
"$sdg" verify "$dir/torus.off" --bounds nonsense=1 2>/dev/null; [ $? -eq 2 ] || fail "bad bound: expected exit 2"
"$sdg" verify "$dir/torus.off" --json /nonexistent-dir/cert.json 2>/dev/null; [ $? -eq 2 ] || fail "unwritable --json: expected exit 2"
"$sdg" verify "$dir/torus.off" --json - | grep -q '"valid": true' || fail "--json - on torus"
[ $failures -eq 0 ] && echo "all sdg verify CLI checks passed"
exit $failures
