#!/usr/bin/env bash
# The command line as a user meets it: outputs checked before any work, progress
# in logs, the formats (.pwn, stdin, stdout, --format, STL), degenerate input,
# huge and tiny coordinates, the mesh's defects, rough edges of messages and
# --help. Usage: cli_usage_test.sh SDG SDG_SAMPLE
set -u
sdg=$(realpath "$1") sample=$(realpath "$2")
work=$(mktemp -d)
trap 'chmod -R u+w "$work"; rm -rf "$work"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/testlib.sh"

"$sample" sphere 500 --seed 7 -o "$work/s.xyz" >/dev/null

# 1. A bad output path fails before the input is read (the input here does not
#    even exist, and the message is about the output), exit 2, nothing written.
expect_bad_output() {  # name expected-text args...
  local name=$1 text=$2; shift 2
  mkdir -p "$work/out"; rm -rf "$work/out"/*
  (cd "$work/out" && "$sdg" reconstruct "$work/missing-input.xyz" "$@" >stdout 2>stderr)
  local status=$?
  if [ $status -ne 2 ]; then fail "$name: exit $status, expected 2"; return; fi
  if ! grep -q "^sdg: error: .*$text" "$work/out/stderr"; then fail "$name: message: $(cat "$work/out/stderr")"; return; fi
  if [ "$(ls "$work/out" | grep -v -e '^stdout$' -e '^stderr$')" != "" ]; then fail "$name: left $(ls "$work/out")"; return; fi
  ok "$name -> $(cat "$work/out/stderr")"
}
expect_bad_output "-o in a missing folder" "-o /nonexistent/x.ply: folder /nonexistent does not exist" -o /nonexistent/x.ply
expect_bad_output "-o where no file can be made" "-o /proc/x.ply: cannot create a file" -o /proc/x.ply
expect_bad_output "-o without extension" "-o noext: no file extension" -o noext
expect_bad_output "-o with a wrong extension" "not .txt" -o m.txt
expect_bad_output "-o a folder" "is a folder" -o /tmp
expect_bad_output "--report in a missing folder" "--report /nonexistent/r.json" -o m.ply --report /nonexistent/r.json
expect_bad_output "--trace in a missing folder" "--trace /nonexistent/t.jsonl" -o m.ply --trace /nonexistent/t.jsonl
touch "$work/plainfile"
expect_bad_output "--stages-dir under a file" "--stages-dir $work/plainfile/st" -o m.ply --stages-dir "$work/plainfile/st"
expect_bad_output "-o - without a format" "give --output-format" -o -
if [ "$(id -u)" -ne 0 ]; then
  mkdir -p "$work/ro"; chmod 555 "$work/ro"
  expect_bad_output "-o in a read-only folder" "cannot create a file in" -o "$work/ro/x.ply"
else
  echo "skip: read-only folder (root writes anywhere; /proc stands in)"
fi

# 2. Progress: one flushed line per step on a non-terminal stderr; a bar on a terminal.
"$sdg" reconstruct "$work/s.xyz" -o "$work/m.ply" 2>"$work/err" >"$work/out.txt"
if [ "$(grep -cE '^sdg: step [1-7]/7 [a-zA-Z ]+: [0-9.]+ s, [0-9]+ edges$' "$work/err")" -eq 7 ] &&
   grep -q '^sdg: step 7/7 triangle filling: ' "$work/err"; then ok "one progress line per step in a log"
else fail "progress lines: $(cat "$work/err")"; fi
"$sdg" reconstruct "$work/s.xyz" -o "$work/m.ply" --quiet 2>"$work/err" >/dev/null
if ! grep -q 'step' "$work/err"; then ok "--quiet: no progress"; else fail "--quiet printed progress"; fi
if command -v script >/dev/null; then
  script -qfec "$sdg reconstruct $work/s.xyz -o $work/m.ply >/dev/null" /dev/null >"$work/tty" 2>&1
  if grep -q 'sdg \[#' "$work/tty" && grep -q '7/7 triangle filling' "$work/tty"; then ok "a bar with step names on a terminal"
  else fail "terminal bar: $(tr '\r' '\n' <"$work/tty" | tail -3)"; fi
else echo "skip: terminal bar (no 'script')"; fi
"$sdg" verify "$work/m.ply" --points "$work/s.xyz" --json "$work/c.json" >"$work/vout" 2>"$work/verr"
if grep -qE '^(VALID|INVALID): ' "$work/vout" && grep -q '^sdg verify: check 10/10 topology: ' "$work/verr" &&
   [ -s "$work/c.json" ]; then ok "verify --json FILE still prints the verdict, and its progress"
else fail "verify: $(cat "$work/vout" "$work/verr")"; fi

# 3. Formats. .pwn (points with normals) with a note that the normals are ignored.
awk '{print $1, $2, $3, 0, 0, 1}' "$work/s.xyz" >"$work/s.pwn"
"$sdg" reconstruct "$work/s.pwn" -o "$work/pwn.off" --quiet >/dev/null 2>"$work/err"
"$sdg" reconstruct "$work/s.xyz" -o "$work/xyz.off" --quiet >/dev/null 2>/dev/null
if cmp -s "$work/pwn.off" "$work/xyz.off" && [ "$(grep -c 'columns 4..6 (normals) ignored' "$work/err")" -eq 1 ]; then
  ok ".pwn reads as points, the normals dropped with one note"
else fail ".pwn: $(cat "$work/err")"; fi
cat "$work/s.xyz" | "$sdg" reconstruct - -o "$work/stdin.off" --quiet >/dev/null 2>&1
"$sdg" reconstruct /dev/stdin -o "$work/devstdin.off" --quiet <"$work/s.xyz" >/dev/null 2>&1
if cmp -s "$work/stdin.off" "$work/xyz.off" && cmp -s "$work/devstdin.off" "$work/xyz.off"; then
  ok "'-' and /dev/stdin read standard input"
else fail "standard input"; fi
cp "$work/s.xyz" "$work/s.txt"
if "$sdg" reconstruct "$work/s.txt" --format xyz -o "$work/fmt.off" --quiet >/dev/null 2>&1 &&
   cmp -s "$work/fmt.off" "$work/xyz.off"; then ok "--format overrides the extension"
else fail "--format xyz"; fi
"$sdg" reconstruct "$work/s.xyz" -o - --output-format off --quiet >"$work/stdout.off" 2>"$work/err"
if cmp -s "$work/stdout.off" "$work/xyz.off" && grep -q '^mesh: ' "$work/err"; then
  ok "-o - writes the mesh to stdout, the summary to stderr"
else fail "-o -"; fi
"$sdg" reconstruct "$work/s.xyz" -o "$work/m.stl" --quiet >/dev/null 2>&1
faces=$(sed -n 2p "$work/xyz.off" | cut -d' ' -f2)
if head -1 "$work/m.stl" | grep -q '^solid sdg' && [ "$(grep -c 'facet normal' "$work/m.stl")" -eq "$faces" ] &&
   tail -1 "$work/m.stl" | grep -q '^endsolid'; then ok "STL output, one facet per face"
else fail "STL"; fi

# 4. Degenerate input: collinear points are refused; a flat grid still makes a surface.
awk 'BEGIN { for (i = 0; i < 100; i++) print i * 0.5, i * 0.25, 1 }' >"$work/line.xyz"
"$sdg" reconstruct "$work/line.xyz" -o "$work/line.ply" >/dev/null 2>"$work/err"
status=$?
if [ $status -eq 2 ] && grep -q 'no surface: all 100 distinct points lie on one line' "$work/err" && [ ! -e "$work/line.ply" ]
then ok "collinear input: exit 2, 'no surface', nothing written"
else fail "collinear: exit $status, $(cat "$work/err")"; fi
awk 'BEGIN { for (i = 0; i < 20; i++) for (j = 0; j < 20; j++) print i, j, 0 }' >"$work/grid.xyz"
if "$sdg" reconstruct "$work/grid.xyz" -o "$work/grid.off" --quiet >/dev/null 2>&1 &&
   [ "$(sed -n 2p "$work/grid.off" | cut -d' ' -f2)" -gt 0 ]; then ok "a flat grid still gives faces"
else fail "flat grid"; fi

# 7. Huge and tiny coordinates: the same faces, coordinates written scaled in exponent form.
"$sample" sphere 1000 --seed 3 -o "$work/u.xyz" >/dev/null
awk '{print $1 "e300", $2 "e300", $3 "e300"}' "$work/u.xyz" >"$work/big.xyz"
awk '{print $1 "e-300", $2 "e-300", $3 "e-300"}' "$work/u.xyz" >"$work/tiny.xyz"
for f in u big tiny; do "$sdg" reconstruct "$work/$f.xyz" -o "$work/$f.off" --quiet >/dev/null 2>&1; done
if cmp -s <(tail -n +1003 "$work/u.off") <(tail -n +1003 "$work/big.off") &&
   cmp -s <(tail -n +1003 "$work/u.off") <(tail -n +1003 "$work/tiny.off") &&
   python3 - "$work" <<'PY'; then
import sys
from decimal import Decimal
w = sys.argv[1]
rows = lambda f: [l.split() for l in open(f"{w}/{f}.off").read().splitlines()[2:1002]]
for u, b, t in zip(rows("u"), rows("big"), rows("tiny")):
    assert all(Decimal(x) * Decimal("1e300") == Decimal(y) and len(y) < 30 for x, y in zip(u, b)), (u, b)
    assert all(Decimal(x) * Decimal("1e-300") == Decimal(y) and len(y) < 30 for x, y in zip(u, t)), (u, t)
PY
  ok "a sphere scaled by 1e300 and 1e-300 gives the same faces, short exact coordinates"
else fail "scaled sphere: $(sed -n 3p "$work/big.off")"; fi

# 17.5 The mesh's defects in the printout and the report; --require-valid. The
# legacy reading set leaves bow-tie vertices on the 500-point uniform sphere
# (the default, paper, may close it).
"$sdg" reconstruct "$work/s.xyz" -o "$work/m.ply" --profile legacy --report "$work/r.json" --quiet >"$work/out.txt" 2>"$work/err"
if grep -qE '^mesh: [0-9]+ faces, [0-9]+ piece\(s\), [0-9]+ boundary loop\(s\), [0-9]+ bow-tie vertex\(es\), [0-9]+ unused point\(s\)' "$work/out.txt" &&
   python3 -c "import json,sys; d=json.load(open(sys.argv[1]))['defects']; assert set(d)=={'pieces','boundary_loops','bowtie_vertices','unused_points'}" "$work/r.json"
then ok "defects printed and in the report"; else fail "defects: $(cat "$work/out.txt")"; fi
bowties=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['defects']['bowtie_vertices'])" "$work/r.json")
if [ "$bowties" -gt 0 ]; then
  if grep -q '^sdg: warning: the mesh would not certify' "$work/err"; then ok "warning when the mesh would not certify"
  else fail "no warning with $bowties bow-ties"; fi
  "$sdg" reconstruct "$work/s.xyz" -o "$work/m.ply" --profile legacy --quiet --require-valid >/dev/null 2>"$work/err"
  status=$?
  if [ $status -eq 1 ] && grep -q 'require-valid: the mesh does not certify: .*non_manifold_vertex' "$work/err"; then
    ok "--require-valid: exit 1 on an invalid mesh"
  else fail "--require-valid: exit $status"; fi
else fail "the 500-point sphere was expected to have bow-tie vertices (the test needs an invalid mesh)"; fi
"$sample" even-torus 800 -o "$work/t.xyz" >/dev/null 2>&1
if "$sdg" reconstruct "$work/t.xyz" -o "$work/t.ply" --quiet --require-valid >"$work/out.txt" 2>"$work/err" &&
   grep -q '^certificate: VALID' "$work/out.txt" && ! grep -q warning "$work/err"; then ok "--require-valid: exit 0 on a valid mesh"
else fail "--require-valid on the even torus: $(cat "$work/err")"; fi

# 8. Rough edges.
printf '0 0 0\n1 0 \001\377\n0 1 0\n' >"$work/bin.xyz"
"$sdg" reconstruct "$work/bin.xyz" -o "$work/x.ply" 2>"$work/err" >/dev/null
if grep -q "bin.xyz:2: not a decimal number: '\\\\x01\\\\xff'" "$work/err"; then ok "binary bytes shown escaped"
else fail "binary: $(cat -v "$work/err")"; fi
printf '1,2,3\n4,5,6\n7,8,9\n' >"$work/comma.xyz"
"$sdg" reconstruct "$work/comma.xyz" -o "$work/x.ply" 2>"$work/err" >/dev/null
if grep -q 'separated by commas' "$work/err"; then ok "comma-separated lines named as such"; else fail "commas: $(cat "$work/err")"; fi
printf '0 0 0 1 1 1\n1 q 0 z 1 1\n0 1 0 1 1 1\n' >"$work/tok.xyz"
"$sdg" reconstruct "$work/tok.xyz" -o "$work/x.ply" 2>"$work/err" >/dev/null
if grep -q "tok.xyz:2: not a decimal number: 'q'" "$work/err"; then ok "the first bad token is named"
else fail "first token: $(cat "$work/err")"; fi
printf '0 0 0\n1e999999 0 0\n0 1 0\n' >"$work/exp.xyz"
"$sdg" reconstruct "$work/exp.xyz" -o "$work/x.ply" 2>"$work/err" >/dev/null
if grep -q 'exponent beyond the limit' "$work/err"; then ok "a huge exponent is named as such"; else fail "exponent: $(cat "$work/err")"; fi
for sub in reconstruct verify params rules fixture explain diff render view; do
  help=$("$sdg" $sub --help 2>&1)
  if ! grep -q 'Exit status:' <<<"$help" || ! grep -q 'Example: sdg ' <<<"$help"; then fail "$sub --help lacks exit status or example"; fi
done
ok "every subcommand's --help lists the exit status and an example"
for sub in explain render view fixture; do
  "$sdg" $sub --help 2>&1 | grep -q -- '--threads' || fail "$sub has no --threads"
done
ok "--threads on explain, render, view, fixture"
"$sdg" reconstruct --help | grep -q 'existing files are replaced' && ok "--help says outputs are replaced" ||
  fail "--help does not say that outputs are replaced"

# 9. Pictures: the up axis from the data (--up overrides), bow-tie vertices marked; the viewer page packed.
if command -v rsvg-convert >/dev/null; then
  awk '{print $1, 3 * $2, $3}' "$work/s.xyz" >"$work/tall.xyz"
  "$sdg" render "$work/tall.xyz" -o "$work/pic" --svg >/dev/null 2>&1
  "$sdg" render "$work/tall.xyz" -o "$work/picz" --svg --up z >/dev/null 2>&1
  if grep -q '(y up)' "$work/pic/points.svg" && grep -q '(z up)' "$work/picz/points.svg"; then
    ok "render: y up for data tallest along y, --up z kept"
  else fail "render up axis: $(grep -o '([xyz] up)' "$work/pic/points.svg")"; fi
  "$sdg" render "$work/s.xyz" -o "$work/pics" --svg --profile legacy >/dev/null 2>&1
  # the picture's fans (cli/stage_scene.cpp) against the mesh topology's (Step 7): the same bow-ties
  if grep -q "${bowties:-?} bow-tie vertex(es) (ringed)" "$work/pics/mesh.svg" && grep -q "stroke='#ff8c00'" "$work/pics/mesh.svg"; then
    ok "render marks the bow-tie vertices, as many as the mesh has"
  else fail "render: no bow-tie marks"; fi
  "$sdg" render "$(dirname "$0")/../fixtures/certified/mobius/input.xyz" -o "$work/picm" --svg >/dev/null 2>&1
  if grep -q "orientation fold" "$work/picm/mesh.svg"; then ok "render marks the fold of a non-orientable mesh"
  else fail "render: no orientation fold on the Möbius strip"; fi
else echo "skip: render (no rsvg-convert)"; fi
if "$sdg" view "$work/s.xyz" -o "$work/v.html" >/dev/null 2>"$work/err"; then
  if grep -q '"explain_gz":"' "$work/v.html" && ! grep -q '"explain":{' "$work/v.html"; then ok "view: explanations packed"
  else fail "view: explanations not packed"; fi
elif grep -q "viewer page .* is missing" "$work/err"; then echo "skip: view (no viewer page)"
else fail "view: $(cat "$work/err")"; fi

finish
