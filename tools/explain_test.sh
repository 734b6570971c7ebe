#!/usr/bin/env bash
# End-to-end checks of sdg explain, diff and render (docs/spec/explain.md):
#  - explain on a hand-made set of two unit squares 9 apart: the EMST edge
#    joining them is deleted in Step 4 by Rule 3 with |ab| = 9, and its
#    numbers are those of the trace; a face and a point are told;
#  - on two coplanar regular 12-gons of radius 1 with centres 3 apart (two
#    rings): the edge between them is deleted by Rule 4, the centroid
#    connection at 90° to both normals and 3 long, the rings 1 apart;
#  - diff of sdg's mesh with itself renumbered (equal, status 0), with a
#    face dropped and one added (status 1, both listed, with the trace's
#    reasons), and with CGAL's Advancing Front mesh of the same points;
#  - ranks of Step 7 print in full (10000, not 1e+04);
#  - refusals told with their deciding numbers (explain_deciding_check.py);
#  - render writes non-empty PNGs whose pixel statistics differ between stages.
set -u
sdg=$1 sample=$2 afsr=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/testlib.sh"
expect_show="head -20"

# --- explain: two squares, input order as written ---------------------------
printf '0 0 0\n1 0 0\n0 1 0\n1 1 0\n10 0 0\n11 0 0\n10 1 0\n11 1 0\n' >"$work/squares.xyz"
"$sdg" reconstruct "$work/squares.xyz" -o "$work/squares.off" --trace "$work/squares.jsonl" >/dev/null ||
  fail "reconstruct squares"
deleted=$(grep '"step":4' "$work/squares.jsonl" | grep -c '"verdict":"rejected"')
[ "$deleted" -eq 1 ] && ok "Step 4 deletes one edge" || fail "Step 4 deleted $deleted edges, expected 1"
"$sdg" explain "$work/squares.jsonl" --edge 4 1 >"$work/edge.txt" || fail "explain --edge exit status"
expect "edge story names the EMST" "$work/edge.txt" "Step 1, EMST: added edge 1–4"
expect "edge story names Rule 3 and its witness" "$work/edge.txt" \
  "Step 4, Rule 3 \(Graph Clustering\): deleted edge 1–4; witness point (1|4); \|ab\| = 9 > 3 × "
expect "edge story: stages" "$work/edge.txt" "SDG\(3\) yes SDG\(4\) no SDG\(5\) no SDG\(6\) no"
# The same from the point file (pipeline run here) and as JSON.
"$sdg" explain "$work/squares.xyz" --edge 1 4 --json >"$work/edge.json" || fail "explain from input"
expect "JSON: the deletion with its values" "$work/edge.json" '"rule": "rule03_graph_clustering"'
expect "JSON: length 9" "$work/edge.json" '"length": 9(\.0)?,'
"$sdg" explain "$work/squares.jsonl" --point 1 --points "$work/squares.xyz" >"$work/point.txt" || fail "explain --point"
expect "point story: EMST degree" "$work/point.txt" "^point 1: EMST degree [1-3]"
expect "point story: Definition 5 sum" "$work/point.txt" "Definition 5 sum [0-9.]+°"
face=$(awk 'NR == 2 { n = $1 } NR == 3 + n { print $2, $3, $4 }' "$work/squares.off")
if [ -n "$face" ]; then
  "$sdg" explain "$work/squares.jsonl" --face $face >"$work/face.txt" || fail "explain --face"
  expect "face story: inserted, with angle and rank" "$work/face.txt" "inserted by sdg: Step 7, .*angle [0-9.]+° at [0-9]+, rank [0-9]+"
else
  fail "the squares have no face"
fi
"$sdg" explain "$work/squares.jsonl" --point 99 >/dev/null 2>"$work/err.txt"
[ $? -eq 2 ] && ok "index out of range: status 2" || fail "index out of range: not status 2"

# --- explain: Rule 4 on two rings ----------------------------------------------
awk 'BEGIN { for (c = 0; c < 2; c++) for (i = 0; i < 12; i++) { a = 2 * 3.14159265358979 * i / 12
             printf "%.6f %.6f 0\n", 3 * c + cos(a), sin(a) } }' >"$work/rings.xyz"
"$sdg" explain "$work/rings.xyz" --edge 0 18 >"$work/rings.txt" || fail "explain on the rings"
expect "Rule 4 with its numbers" "$work/rings.txt" \
  "Step 4, Rule 4 \(Ring Clustering\): deleted edge 0–18; witness rings \(24 points\); the centroid connection makes 90° and 90° with the ring normals \(both > 60°, Definition 3\) and its length 3 exceeds the smallest ring distance 1$"

# --- diff ---------------------------------------------------------------------
"$sample" even-torus 2000 -o "$work/torus.xyz" >/dev/null
"$sdg" reconstruct "$work/torus.xyz" -o "$work/torus.off" --trace "$work/torus.jsonl" >/dev/null || fail "reconstruct torus"
# B: the same mesh with the vertices in reverse order.
awk 'NR == 2 { n = $1; f = $2 } NR > 2 && NR <= 2 + n { v[NR - 3] = $0 }
     NR > 2 + n { print "3", n - 1 - $2, n - 1 - $3, n - 1 - $4 > "/dev/stderr" }
     END { print "OFF"; print n, f, 0; for (i = n - 1; i >= 0; --i) print v[i] }' \
  "$work/torus.off" >"$work/reversed.off" 2>"$work/reversed.faces"
cat "$work/reversed.faces" >>"$work/reversed.off"
"$sdg" diff "$work/torus.off" "$work/reversed.off" >"$work/diff0.txt"
[ $? -eq 0 ] && ok "diff of a renumbered copy: status 0" || fail "diff of a renumbered copy: $(head -1 "$work/diff0.txt")"
# C: first face dropped, the face 0 1 2 (not sdg's) added.
dropped=$(awk 'NR == 2 { n = $1 } NR == 3 + n { print $2, $3, $4 }' "$work/torus.off" | tr ' ' '\n' | sort -n | tr '\n' ' ' | sed 's/ $//')
awk 'NR == 2 { n = $1; print; next } NR == 3 + n { print "3 0 1 2"; next } { print }' "$work/torus.off" >"$work/changed.off"
"$sdg" diff "$work/torus.off" "$work/changed.off" --trace "$work/torus.jsonl" >"$work/diff1.txt"
[ $? -eq 1 ] && ok "diff with a changed face: status 1" || fail "diff with a changed face: not status 1"
expect "diff counts" "$work/diff1.txt" "4000 faces; B .*: 4000 faces; 3999 common, 1 only in A, 1 only in B"
expect "the dropped face, inserted by sdg" "$work/diff1.txt" "^  $dropped: inserted by sdg: Step 7"
expect "the added face, with sdg's reason" "$work/diff1.txt" "^  0 1 2: (pair at|never considered)"
# Against CGAL's Advancing Front Surface Reconstruction of the same points.
"$afsr" "$work/torus.xyz" "$work/afsr.off" >/dev/null 2>&1 || fail "sdg-afsr"
"$sdg" diff "$work/torus.off" "$work/afsr.off" --points "$work/torus.xyz" --trace "$work/torus.jsonl" >"$work/diff2.txt"
status=$?
[ $status -le 1 ] && ok "diff against AFSR: status $status, $(head -1 "$work/diff2.txt")" || fail "diff against AFSR: status $status"
if [ $status -eq 1 ]; then
  lines=$(grep -c '^  [0-9]* [0-9]* [0-9]*: ' "$work/diff2.txt")
  listed=$(head -1 "$work/diff2.txt" | sed -E 's/.* ([0-9]+) only in A, ([0-9]+) only in B/\1 \2/' | awk '{ print $1 + $2 }')
  [ "$lines" -eq "$listed" ] && ok "every differing face listed with a reason ($lines)" || fail "listed $lines faces, expected $listed"
fi

# Stage graphs: SDG(3) and SDG(4) of the squares differ by the edge Rule 3 deleted.
"$sdg" reconstruct "$work/squares.xyz" -o "$work/sq.off" --stages-dir "$work/sqstages" >/dev/null || fail "squares stages"
"$sdg" diff "$work/sqstages/sdg3.obj" "$work/sqstages/sdg4.obj" --trace "$work/squares.jsonl" >"$work/diff3.txt"
[ $? -eq 1 ] && ok "diff of SDG(3) and SDG(4): status 1" || fail "diff of SDG(3) and SDG(4): not status 1"
expect "diff of graphs: counts" "$work/diff3.txt" "^A .*sdg3.obj: 7 edges; B .*sdg4.obj: 6 edges; 6 common, 1 only in A, 0 only in B"
expect "diff of graphs: the deleted edge and why" "$work/diff3.txt" "^  1 4: .*Step 4, Rule 3 \(Graph Clustering\): deleted edge 1–4"
"$sdg" diff "$work/sqstages/sdg3.obj" "$work/sqstages/sdg3.obj" >/dev/null
[ $? -eq 0 ] && ok "diff of a graph with itself: status 0" || fail "diff of a graph with itself: not status 0"
"$sdg" diff "$work/sqstages/sdg6.obj" "$work/sqstages/mesh.obj" --trace "$work/squares.jsonl" >"$work/diff6.txt"
expect "diff of SDG(6) and the mesh: the closing edges" "$work/diff6.txt" "mesh.obj: [0-9]+ edges of its faces; [0-9]+ common, 0 only in A, [1-9][0-9]* only in B"

# --- explain: ranks in full ---------------------------------------------------
# An even sphere of 1000 points: Step 7 considers more than 10000 edge pairs;
# the 10000th is told with its rank in full (not 1e+04).
"$sample" even-sphere 1000 -o "$work/sphere.xyz" >/dev/null
"$sdg" reconstruct "$work/sphere.xyz" -o "$work/sphere.off" --trace "$work/sphere.jsonl" --quiet >/dev/null ||
  fail "reconstruct sphere"
late=$(grep '"step":7' "$work/sphere.jsonl" | grep -m1 '"rank":10000\.0' | grep -o '"candidate":\[[0-9,]*\]' | grep -o '[0-9][0-9,]*' | tr , ' ')
if [ -z "$late" ]; then fail "no Step 7 decision of rank 10000 on the sphere"; else
  "$sdg" explain "$work/sphere.jsonl" --face $late >"$work/late.txt" || fail "explain --face $late"
  expect "a rank of five digits in full" "$work/late.txt" "rank 10000 in the queue"
  if grep -q "e+0" "$work/late.txt"; then fail "a number in exponent form: $(grep -m1 'e+0' "$work/late.txt")"; fi
fi

# --- explain: deciding numbers -------------------------------------------------
# Poisson-disk samples (a cube, a plane with a hole, a torus, a cup) and an
# even cup: the
# first refusal by each rule below, told
# by explain with the points, states its deciding quantity against the
# threshold, and the value agrees with tools/explain_deciding_check.py's own
# computation from the coordinates.
for shape in pd-cube:600 pd-plane-hole:600 pd-torus:800 pd-cup:800 even-cup:600; do
  count=${shape#*:} shape=${shape%:*}
  "$sample" $shape $count -o "$work/$shape.xyz" >/dev/null
  "$sdg" reconstruct "$work/$shape.xyz" -o "$work/$shape.off" --trace "$work/$shape.jsonl" --quiet >/dev/null ||
    fail "reconstruct $shape"
done
deciding() {  # SHAPE RULE STEP
  if python3 "$(dirname "$0")/explain_deciding_check.py" "$sdg" "$work/$1.jsonl" "$work/$1.xyz" "$2" "$3" \
      >"$work/deciding.txt"; then ok "deciding number: $(cat "$work/deciding.txt")"; else fail "$(cat "$work/deciding.txt")"; fi
}
deciding pd-plane-hole rule01 5
deciding pd-torus rule01 6
# The same refusal told under a threshold it does not cross: "not <", and a hint at the parameters.
line=$(grep -n '"rule":"rule01_overlaying_edges","step":6' "$work/pd-torus.jsonl" | grep '"rejected"' | head -1 | cut -d: -f1)
edge=$(sed -n "${line}p" "$work/pd-torus.jsonl" | grep -o '"candidate":\[[0-9,]*\]' | grep -o '[0-9][0-9,]*' | tr , ' ')
"$sdg" explain "$work/pd-torus.jsonl" --edge $edge --points "$work/pd-torus.xyz" --param edge_overlay_anglemin=5 >"$work/r1.txt"
expect "Rule 1 under another threshold: not beyond it" "$work/r1.txt" \
  "\[trace line $line\].*overlay_plane_angle = 9\.93[0-9]*° at [0-9]+–[0-9]+ not < 5° \(edge_overlay_anglemin as given to explain"
"$sdg" explain "$work/pd-torus.jsonl" --edge $edge --points "$work/pd-torus.xyz" --json >"$work/r1.json"
expect "JSON: the deciding number" "$work/r1.json" '"quantity": "overlay_plane_angle"'
"$sdg" explain "$work/pd-torus.jsonl" --edge $edge >"$work/r1-nopoints.txt"
if grep -q "overlay_plane_angle" "$work/r1-nopoints.txt"; then fail "a deciding number without the points"; else ok "no deciding number without the points"; fi
deciding pd-plane-hole rule01 7
deciding pd-cube rule02 7
deciding pd-cube rule05 5
deciding pd-plane-hole rule06 6
deciding pd-cube def4 6
deciding even-cup rule11 7
deciding pd-cup rule12 7
deciding pd-cup rule13 7

# --- render -------------------------------------------------------------------
"$sample" even-two-spheres 600 -o "$work/two.xyz" >/dev/null
"$sdg" render "$work/two.xyz" -o "$work/png" --fill 1 >"$work/render.txt" || fail "render"
expected="points sdg1 sdg2 sdg3 sdg4 sdg5 sdg6 fill1 mesh"
for name in $expected; do [ -s "$work/png/$name.png" ] || fail "render: $name.png missing or empty"; done
node - "$work/png" $expected <<'JS' || fail "render: pixel statistics"
// Decodes each PNG (8-bit RGB/RGBA, as rsvg-convert writes) and compares the stages' pixel statistics.
const fs = require('fs'), zlib = require('zlib');
const [dir, ...names] = process.argv.slice(2);
function stats(file) {
  const b = fs.readFileSync(file);
  let pos = 8, w = 0, h = 0, type = 0, idat = [];
  while (pos < b.length) {
    const len = b.readUInt32BE(pos), kind = b.toString('ascii', pos + 4, pos + 8), body = b.subarray(pos + 8, pos + 8 + len);
    if (kind === 'IHDR') { w = body.readUInt32BE(0); h = body.readUInt32BE(4); type = body[9]; if (body[8] !== 8 || body[12]) throw new Error('unsupported PNG'); }
    if (kind === 'IDAT') idat.push(body);
    pos += 12 + len;
  }
  const bpp = type === 6 ? 4 : 3, raw = zlib.inflateSync(Buffer.concat(idat)), stride = w * bpp;
  const px = Buffer.alloc(h * stride);
  for (let y = 0; y < h; y++) {
    const f = raw[y * (stride + 1)], line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; x++) {
      const a = x >= bpp ? px[y * stride + x - bpp] : 0, up = y ? px[(y - 1) * stride + x] : 0, c = x >= bpp && y ? px[(y - 1) * stride + x - bpp] : 0;
      const p = a + up - c, pa = Math.abs(p - a), pb = Math.abs(p - up), pc = Math.abs(p - c);
      const pred = [0, a, up, (a + up) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? up : c][f];
      px[y * stride + x] = (line[x] + pred) & 255;
    }
  }
  let ink = 0, colour = 0;
  for (let i = 0; i < px.length; i += bpp) {
    const [r, g, bl] = [px[i], px[i + 1], px[i + 2]];
    if (r + g + bl < 720) ink++;
    if (Math.max(r, g, bl) - Math.min(r, g, bl) > 60) colour++;
  }
  return { w, h, ink, colour };
}
const all = names.map((n) => [n, stats(`${dir}/${n}.png`)]);
let bad = 0;
for (const [n, s] of all) { console.log(`${n}.png: ${s.w}x${s.h}, ${s.ink} inked, ${s.colour} coloured pixels`); if (s.ink < 1000) bad++; }
const keys = all.map(([, s]) => s.ink + ' ' + s.colour);
if (new Set(keys).size !== keys.length) { console.log('two pictures have the same statistics'); bad++; }
const by = Object.fromEntries(all);
if (!(by.sdg1.colour < by.sdg2.colour)) { console.log('SDG(2) adds no coloured (blue) edges'); bad++; }
if (!(by.fill1.ink < by.mesh.ink)) { console.log('fill1 is not a part of the mesh'); bad++; }
process.exit(bad ? 1 : 0);
JS

finish
