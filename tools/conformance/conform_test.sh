#!/usr/bin/env bash
# End-to-end checks of `sdg conform` (docs/spec/conformance.md):
#  - an "implementation" that copies a bundle's own stages and mesh is
#    identical in all seven stages and the mesh (exit 0);
#  - one that drops an edge of SDG(2) is reported different (exit 1) at that
#    edge, with sdg's Step 2 decision from the trace;
#  - the float implementation of Steps 1-2 (float_steps12.py) is identical on
#    generic samples, departs on a unit grid at an EMST edge of an exact tie,
#    and on cone_boundary.xyz at the Step 2 edge exactly on the cone boundary;
#  - a failing implementation, one that writes nothing, a declared reading set (compared
#    under it), and an unknown reading set (exit 2) are reported, with JSON and Markdown reports.
set -u
sdg=$1 sample=$2 here=$3 bundle=$4
python=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/../testlib.sh"
status() {  # name expected actual
  [ "$2" -eq "$3" ] && ok "$1: exit status $3" || fail "$1: exit status $3, expected $2"
}
float="$python $here/float_steps12.py {in} {outdir}"

"$sdg" conform --impl "cp $bundle/sdg*.obj $bundle/mesh.obj {outdir}" "$bundle" >"$work/copy.txt"
status "copy of the bundle" 0 $?
expect "copy: every stage identical" "$work/copy.txt" '^  SDG\(7\) \(sdg7.obj\): identical'
expect "copy: mesh identical" "$work/copy.txt" '^  mesh \(mesh.obj\): identical'

# Drop the first Step 2 edge of SDG(2).
drop=$(awk '/^g step2/{s=1; next} /^g /{s=0} s && /^l /{print $2 - 1, $3 - 1; exit}' "$bundle/sdg2.obj")
cat >"$work/drop.sh" <<SH
cp "$bundle/sdg2.obj" "\$2/sdg2.obj"
awk -v a=\$(( ${drop% *} + 1 )) -v b=\$(( ${drop#* } + 1 )) '!(\$1 == "l" && \$2 == a && \$3 == b)' "$bundle/sdg2.obj" >"\$2/sdg2.obj"
SH
"$sdg" conform --impl "bash $work/drop.sh {in} {outdir}" "$bundle" --json "$work/drop.json" >"$work/drop.txt"
status "an edge dropped" 1 $?
expect "drop: the edge named" "$work/drop.txt" "first in sdg's decision order: edge ${drop% *}–${drop#* } \(sdg: present, group step2; theirs: absent\)"
expect "drop: sdg's Step 2 decision quoted" "$work/drop.txt" 'Step 2, leaf extension: added edge'
expect "drop: JSON report" "$work/drop.json" '"only_sdg": 1'

mkdir -p "$work/generic"
for shape in pd-sphere pd-torus pd-mobius torus; do "$sample" "$shape" 400 --seed 5 -o "$work/generic/$shape.xyz"; done
"$sdg" conform --impl "$float" "$work/generic" --markdown "$work/generic.md" >"$work/generic.txt"
status "float on generic samples" 0 $?
expect "float generic: verdict" "$work/generic.txt" '^verdict: 4 of 4 input\(s\) identical'
expect "float generic: Markdown table" "$work/generic.md" '^\| pd-torus \| SDG\(2\) \| identical \|'

"$sample" grid 100 -o "$work/grid.xyz"
"$sdg" conform --impl "$float" "$work/grid.xyz" >"$work/grid.txt"
status "float on a grid" 1 $?
expect "float grid: first EMST edge of a tie" "$work/grid.txt" '^    first in sdg.s decision order: edge 0–10 '
expect "float grid: sdg's rule" "$work/grid.txt" 'Step 1, EMST: added edge 0–10'
expect "float grid: the tie" "$work/grid.txt" 'exact tie: \|0–10\|² = 1 = '

"$sdg" conform --impl "$float" "$here/inputs/cone_boundary.xyz" >"$work/cone.txt"
status "float on the cone boundary" 1 $?
expect "cone: SDG(1) identical" "$work/cone.txt" '^  SDG\(1\) \(sdg1.obj\): identical'
expect "cone: the Step 2 edge" "$work/cone.txt" 'edge 1–2 \(sdg: present, group step2; theirs: absent\)'
expect "cone: on the boundary" "$work/cone.txt" "45° off the leaf edge's continuation \(the cone's half-opening is 45°\)"

"$sdg" conform --impl 'exit 3' "$work/grid.xyz" >"$work/failed.txt"
status "a failing implementation" 1 $?
expect "failed: reported" "$work/failed.txt" 'exited with status 3'
"$sdg" conform --impl 'true' "$work/grid.xyz" >"$work/nothing.txt"
status "an implementation writing nothing" 1 $?
expect "nothing: reported" "$work/nothing.txt" 'nothing written'
"$sdg" conform --impl "$float; echo '{\"profile\": \"closed-surface\"}' >{outdir}/readings.json" "$work/grid.xyz" \
  --json "$work/declared.json" >"$work/declared.txt" 2>&1
status "a declared reading set (the grid still departs at SDG(1))" 1 $?
expect "declared: compared under it" "$work/declared.json" '"profile": "closed-surface"'
"$sdg" conform --impl "$float; echo '{\"profile\": \"nonesuch\"}' >{outdir}/readings.json" "$work/grid.xyz" \
  >"$work/readings.txt" 2>&1
status "an unknown reading set" 2 $?
expect "readings: named" "$work/readings.txt" 'nonesuch'

finish
