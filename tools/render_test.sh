#!/usr/bin/env bash
# End-to-end checks of the teaching options of `sdg render` (docs/spec/explain.md),
# on the SVG it keeps with --svg and on the PNG pixels:
#  - hidden lines: SDG(1) of two spheres is drawn over white occluders (the
#    mesh's faces) and has fewer inked pixels than with --no-occlude;
#  - layout: the drawing area is at least 60 % of the picture's height and the
#    whole width; the legend lies below it;
#  - captions: with --disable rule13 the mesh's caption says "Rule 13 off" and
#    the notes "without rule13" and the changed parameter with its default;
#  - --decision on the two squares' Rule 3 deletion draws SDG(4) with the edge,
#    the witness point and the sentence; --highlight, --around, --index-labels,
#    --label, --new-only, --slides (a PDF with one page per picture);
#  - every scenario fixture renders.
set -u
sdg=$1 sample=$2 scenarios=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/testlib.sh"
ink() {  # the number of non-white pixels of a PNG
  node -e '
const fs = require("fs"), zlib = require("zlib"); const b = fs.readFileSync(process.argv[1]);
let pos = 8, w = 0, h = 0, type = 0, idat = [];
while (pos < b.length) { const len = b.readUInt32BE(pos), kind = b.toString("ascii", pos + 4, pos + 8), body = b.subarray(pos + 8, pos + 8 + len);
  if (kind === "IHDR") { w = body.readUInt32BE(0); h = body.readUInt32BE(4); type = body[9]; }
  if (kind === "IDAT") idat.push(body); pos += 12 + len; }
const bpp = type === 6 ? 4 : 3, raw = zlib.inflateSync(Buffer.concat(idat)), stride = w * bpp, px = Buffer.alloc(h * stride);
for (let y = 0; y < h; y++) { const f = raw[y * (stride + 1)], line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
  for (let x = 0; x < stride; x++) { const a = x >= bpp ? px[y * stride + x - bpp] : 0, up = y ? px[(y - 1) * stride + x] : 0, c = x >= bpp && y ? px[(y - 1) * stride + x - bpp] : 0;
    const p = a + up - c, pa = Math.abs(p - a), pb = Math.abs(p - up), pc = Math.abs(p - c);
    px[y * stride + x] = (line[x] + [0, a, up, (a + up) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? up : c][f]) & 255; } }
let n = 0; for (let i = 0; i < px.length; i += bpp) if (px[i] + px[i + 1] + px[i + 2] < 720) n++;
console.log(n);' "$1"
}

"$sample" even-two-spheres 600 -o "$work/two.xyz" >/dev/null
"$sdg" reconstruct "$work/two.xyz" -o "$work/two.off" --stages-dir "$work/stages" --trace "$work/two.jsonl" >/dev/null ||
  fail "reconstruct two spheres"

# --- hidden lines and layout ----------------------------------------------------
"$sdg" render "$work/stages" -o "$work/occ" --stage 1 --svg >/dev/null || fail "render occluded"
"$sdg" render "$work/stages" -o "$work/all" --stage 1 --svg --no-occlude >/dev/null || fail "render --no-occlude"
expect "occluders: white faces in the drawing" "$work/occ/sdg1.svg" "<polygon points='[^']*' fill='#ffffff'"
if grep -q "fill='#ffffff' stroke='#ffffff'" "$work/all/sdg1.svg"; then fail "--no-occlude still draws occluders"; else ok "--no-occlude: no occluders"; fi
a=$(ink "$work/occ/sdg1.png") b=$(ink "$work/all/sdg1.png")
[ "$a" -lt "$b" ] && ok "hidden lines removed: $a < $b inked pixels" || fail "occlusion hides nothing: $a vs $b inked pixels"
read -r area_w area_h < <(sed -nE "s/.*<clipPath id='area'><rect x='[0-9.]+' y='[0-9.]+' width='([0-9.]+)' height='([0-9.]+)'.*/\1 \2/p" "$work/occ/sdg1.svg")
awk -v w="$area_w" -v h="$area_h" 'BEGIN { exit !(w >= 0.9 * 960 && h >= 0.6 * 640) }' &&
  ok "the drawing gets ${area_w}x${area_h} of 960x640" || fail "the drawing area is only ${area_w}x${area_h}"
legend_y=$(grep -o "<text x='[0-9.]*' y='[0-9.]*' font-size='12.5'>SDG(1)" "$work/occ/sdg1.svg" | sed -E "s/.* y='([0-9.]+)'.*/\1/")
awk -v y="${legend_y:-0}" -v h="$area_h" 'BEGIN { exit !(y > h) }' && ok "legend below the drawing (y $legend_y)" ||
  fail "legend not below the drawing: y '${legend_y}'"

# --- captions: rule set and parameters -------------------------------------------
"$sdg" render "$work/two.xyz" -o "$work/cap" --stage mesh --svg --disable rule13 --param facepair_anglemin=50 >/dev/null ||
  fail "render with a rule off"
expect "caption: Rule 13 off" "$work/cap/mesh.svg" "Step 7: triangle filling \(Rules 1, 2, 9–12, 14; Definition 5; Rule 13 off\)"
expect "notes: the rule set" "$work/cap/mesh.svg" "rules: without rule13"
expect "notes: the changed parameter" "$work/cap/mesh.svg" "parameters: facepair_anglemin = 50 \(default 60\)"
"$sdg" render "$work/stages" -o "$work/cap2" --stage 7 --stage mesh --svg --trace "$work/two.jsonl" >/dev/null ||
  fail "render a stages folder with its trace"
expect "stages folder: the rule set from the trace" "$work/cap2/mesh.svg" "rules: all [0-9]+ rules and [0-9]+ definitions of the paper"

# --- a decision: the two squares' Rule 3 deletion -----------------------------------
printf '0 0 0\n1 0 0\n0 1 0\n1 1 0\n10 0 0\n11 0 0\n10 1 0\n11 1 0\n' >"$work/squares.xyz"
"$sdg" render "$work/squares.xyz" -o "$work/dec" --decision 1,4 --svg --label 1=a --label 4=b >/dev/null ||
  fail "render --decision"
[ -s "$work/dec/sdg4.png" ] && ok "--decision draws the decision's stage (SDG(4))" || fail "--decision: no sdg4.png"
expect "--decision: the sentence" "$work/dec/sdg4.svg" "Step 4, Rule 3 \(Graph Clustering\): deleted edge 1–4; witness point"
expect "--decision: the candidate" "$work/dec/sdg4.svg" "stroke='#e8008a'"
expect "--decision: the witness" "$work/dec/sdg4.svg" "<circle [^>]*stroke='#f0a800'"
expect "--label: the names" "$work/dec/sdg4.svg" "font-weight='bold'[^>]*>a</text>"
"$sdg" render "$work/squares.xyz" -o "$work/dec2" --decision 99999 >/dev/null 2>&1
[ $? -eq 2 ] && ok "--decision of a missing line: status 2" || fail "--decision of a missing line: not status 2"

# --- highlight, zoom, labels, new only, slides ----------------------------------------
"$sdg" render "$work/stages" -o "$work/hl" --stage 6 --svg --highlight 0,1,2 --witness 5 >/dev/null || fail "render --highlight"
expect "--highlight: a face" "$work/hl/sdg6.svg" "<polygon points='[^']*' fill='#e8008a' fill-opacity"
"$sdg" render "$work/stages" -o "$work/zoom" --stage 6 --svg --around 0 --index-labels >/dev/null || fail "render --around"
expect "--around: the note" "$work/zoom/sdg6.svg" "within [0-9.]+ of point 0"
labels=$(grep -c "fill='#102040'" "$work/zoom/sdg6.svg")
[ "$labels" -gt 3 ] && [ "$labels" -lt 200 ] && ok "--around --index-labels: $labels labels" || fail "--around --index-labels: $labels labels"
"$sdg" render "$work/stages" -o "$work/new" --stage 2 --svg --new-only >/dev/null || fail "render --new-only"
expect "--new-only: the rest grey" "$work/new/sdg2.svg" "stroke='#b8b8b8'"
"$sdg" render "$work/stages" -o "$work/slides" --slides --stage 1 --stage 2 >/dev/null || fail "render --slides"
pages=$(grep -ac "/Type /Page\b" "$work/slides/slides.pdf" 2>/dev/null || echo 0)
[ "$pages" -eq 2 ] && ok "--slides: 2 pages" || fail "--slides: $pages pages in slides.pdf"

# --- scenario fixtures -------------------------------------------------------------------
n=0
for f in "$scenarios"/*.json; do
  "$sdg" render "$f" -o "$work/scen" >/dev/null || fail "render $(basename "$f")"
  n=$((n + 1))
done
count=$(ls "$work/scen"/*.png 2>/dev/null | wc -l)
[ "$count" -eq "$n" ] && ok "every scenario fixture rendered ($n)" || fail "$count of $n scenario pictures"

finish
