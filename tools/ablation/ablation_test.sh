#!/usr/bin/env bash
# Rule ablation on the paper's figures (docs/spec/rules.md), end to end through
# `sdg reconstruct --disable` and `sdg verify --json`:
# - Figure 11, a plane with a hole: the default keeps the hole (2 boundary
#   loops); without Rule 13 (no border detection) it is closed (1 loop).
# - Figure 12, a point a on a ridge b a c with flank points d, e: the default
#   refuses the perpendicular triangle d a e by Rule 14; without Rule 14 it is
#   inserted.
# Usage: ablation_test.sh SDG FIXTURES_ABLATION_DIR
set -u
sdg=$1 dir=$2
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/../testlib.sh"

loops() {  # the certificate's boundary loop count
  python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["topology"]["boundary_loops"])' "$1"
}
has_face() {  # mesh.obj a b c (0-based input indices): exit 0 when the face is there
  python3 - "$@" <<'PY'
import sys
want = sorted(int(x) + 1 for x in sys.argv[2:5])
faces = [sorted(map(int, l.split()[1:4])) for l in open(sys.argv[1]) if l.startswith("f ")]
sys.exit(0 if want in faces else 1)
PY
}

fig11=$dir/fig11_plane_with_hole.xyz
for run in default rule13; do
  args=(); [ $run = rule13 ] && args=(--disable rule13)
  "$sdg" reconstruct "$fig11" -o "$work/fig11_$run.obj" "${args[@]}" >/dev/null || fail "fig11 $run: reconstruct"
  "$sdg" verify "$work/fig11_$run.obj" --points "$fig11" --json "$work/fig11_$run.json" >/dev/null
done
[ "$(loops "$work/fig11_default.json")" = 2 ] && ok "Fig. 11: the default keeps the hole (2 boundary loops)" ||
  fail "Fig. 11: default has $(loops "$work/fig11_default.json") boundary loops, expected 2"
[ "$(loops "$work/fig11_rule13.json")" = 1 ] && ok "Fig. 11: without Rule 13 the hole is closed (1 boundary loop)" ||
  fail "Fig. 11: without Rule 13 $(loops "$work/fig11_rule13.json") boundary loops, expected 1"

fig12=$dir/fig12_ridge.xyz  # a b c d e = input 0 1 2 3 4
"$sdg" reconstruct "$fig12" -o "$work/fig12_default.obj" --trace "$work/fig12.jsonl" >/dev/null || fail "fig12: reconstruct"
"$sdg" reconstruct "$fig12" -o "$work/fig12_rule14.obj" --disable rule14 >/dev/null || fail "fig12: reconstruct without Rule 14"
refused_by() {  # trace rule a b c: exit 0 when Step 7 refused the triangle abc (input indices) by that rule
  python3 - "$@" <<'PY'
import json, sys
want = sorted(map(int, sys.argv[3:6]))
for line in open(sys.argv[1]):
    d = json.loads(line)
    if d["step"] == 7 and sorted(d["candidate"]) == want and d["verdict"] == "rejected" and d["rule"] == sys.argv[2]:
        sys.exit(0)
sys.exit(1)
PY
}
if ! has_face "$work/fig12_default.obj" 0 3 4 && refused_by "$work/fig12.jsonl" rule14 0 3 4; then
  ok "Fig. 12: the default refuses the perpendicular triangle d a e (Rule 14)"
else
  fail "Fig. 12: the default should refuse d a e by Rule 14"
fi
has_face "$work/fig12_rule14.obj" 0 3 4 && ok "Fig. 12: without Rule 14 the triangle d a e is inserted" ||
  fail "Fig. 12: without Rule 14 d a e should be inserted"

# A step that cannot run without a rule refuses the rule set: exit status 2, one message.
"$sdg" reconstruct "$fig12" -o "$work/x.obj" --disable def4 >/dev/null 2>"$work/err"
[ $? -eq 2 ] && [ ! -e "$work/x.obj" ] && grep -q "^sdg: error: def4" "$work/err" &&
  ok "--disable def4: $(cat "$work/err")" || fail "--disable def4 should exit with status 2"
"$sdg" reconstruct "$fig12" -o "$work/x.obj" --disable def5 >/dev/null 2>"$work/err"
[ $? -eq 2 ] && grep -q "^sdg: error: rule14" "$work/err" && ok "--disable def5: $(cat "$work/err")" ||
  fail "--disable def5 without rule14 should exit with status 2"
[ "$("$sdg" rules | grep -cE '^(rule(0[1-9]|1[0-4])|def[1-5])  ')" = 19 ] && ok "sdg rules lists 14 rules and 5 definitions" ||
  fail "sdg rules should list 14 rules and 5 definitions"

finish
