#!/usr/bin/env bash
# The deciding numbers `sdg explain` recomputes from the replayed run
# (cli/explain_deciding_replay.hpp, cli/explain_rule03.hpp, Definition 1 in
# cli/explain_deciding.cpp), pinned on small inputs:
#  - Rule 14 on Fig. 12's ridge: the best Definition 5 value with d a e
#    (247.38°) below the optimum of a's fan (494.76°);
#  - Rule 5 on Fig. 11's plane: Definition 2 fails at 61 (86.91°) while the
#    length bound held (0.3898 <= 2 × 0.344);
#  - Rule 7 on the cube under --profile legacy: edge 0–1's nearest almost
#    parallel edge 2–3 lies ahead on its line (arc 0° < 45°);
#  - Definition 1 on a 24-gon with one vertex pulled in: condition 4 fails
#    at 23–0–1–2 (the turn normals 180° apart);
#  - Rule 3 for an edge it kept (the linked tori's 185–469: 0.4001 <= 3 ×
#    0.1818 at 185) and the same edge deleted at factor 2, in text and JSON.
set -u
sdg=$1 sample=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/../testlib.sh"
X=$src/fixtures/ablation

"$sdg" reconstruct "$X/fig12_ridge.xyz" -o "$work/f12.off" --trace "$work/f12.jsonl" --quiet >/dev/null
"$sdg" explain "$work/f12.jsonl" --face 0 3 4 --points "$X/fig12_ridge.xyz" >"$work/f12.txt"
expect "Rule 14: the candidate's best sum against the optimum" "$work/f12.txt" \
  '\[trace line 18\] Step 7, Rule 14 .*def5_sum_with_candidate = 247\.38° at 0 < 494\.76° \(def5_optimal_sum\)'
"$sdg" explain "$work/f12.jsonl" --face 0 3 4 --points "$X/fig12_ridge.xyz" --json >"$work/f12.json"
python3 - "$work/f12.json" <<'PY' && ok "Rule 14 in JSON" || fail "Rule 14 in JSON"
import json, sys
d = [p["deciding"] for p in json.load(open(sys.argv[1]))["pairs"] if p["line"] == 18][0]
assert d["quantity"] == "def5_sum_with_candidate" and d["threshold"] == "def5_optimal_sum", d
assert abs(d["value"] - 247.38) < 0.01 and abs(d["threshold_value"] - 494.76) < 0.01 and d["decides"], d
assert d["at"] == [0] and d["kept_faces"] == 0 and d["neighbours"] == 4, d
PY

"$sdg" reconstruct "$X/fig11_plane_with_hole.xyz" -o "$work/f11.off" --trace "$work/f11.jsonl" --quiet >/dev/null
"$sdg" explain "$work/f11.jsonl" --edge 61 62 --points "$X/fig11_plane_with_hole.xyz" >"$work/f11.txt"
expect "Rule 5: the path angle, and the length bound that held" "$work/f11.txt" \
  'path_angle = 86\.91° at 61 < 170° \(path_classifier_anglemin\); the length bound held: connection_length = 0\.3898 at 61–62 <= 2 × 0\.344 = 0\.6879 \(path_conn_factormax × longer_end_edge_length\)'

cube=$src/fixtures/certified/cube/input.xyz
"$sdg" reconstruct "$cube" -o "$work/cube.off" --trace "$work/cube.jsonl" --profile legacy --quiet >/dev/null 2>&1
"$sdg" explain "$work/cube.jsonl" --edge 0 1 --points "$cube" >"$work/cube.txt"
expect "Rule 7: the search-space angle of the nearest almost parallel edge" "$work/cube.txt" \
  'Rule 7 \(Search Space\): considered edge 0–1 .*search_space_arc = 0° at 2–3 < 45° \(search_space_anglemin\) \(nearest almost parallel edge without a common point, midpoint distance 0\.4\)'

python3 -c "
import math
for k in range(24):
    r = 0.95 if k == 0 else 1.0
    print('%.6f %.6f 0' % (r * math.cos(2 * math.pi * k / 24), r * math.sin(2 * math.pi * k / 24)))" >"$work/dent.xyz"
"$sdg" reconstruct "$work/dent.xyz" -o "$work/dent.off" --trace "$work/dent.jsonl" --quiet >/dev/null 2>&1
"$sdg" explain "$work/dent.jsonl" --edge 0 1 --points "$work/dent.xyz" >"$work/dent.txt"
expect "Definition 1: condition 4's turn normals" "$work/dent.txt" \
  'Definition 1 \(ring\): rejected cycle .*\(condition 4 fails\); turn_normal_angle = 180\.00° at 23–0–1–2 >= 90° \(right_angle\)'

"$sample" even-linked-tori 620 -o "$work/tori.xyz" >/dev/null
"$sdg" reconstruct "$work/tori.xyz" -o "$work/t3.off" --trace "$work/t3.jsonl" --quiet >/dev/null
"$sdg" explain "$work/t3.jsonl" --edge 185 469 --points "$work/tori.xyz" >"$work/t3.txt"
expect "Rule 3 for a kept edge" "$work/t3.txt" 'Rule 3 \(Graph Clustering\) recomputed on SDG\(3\): kept, condition 1 holds at both end points'
expect "Rule 3 for a kept edge: the numbers at 185" "$work/t3.txt" \
  'at 185: \|ab\| = 0\.4001 <= 3 × 0\.1818 = 0\.5455 \(clustering_factormax × the average length of the 35 edges of Nbhd\(185\)\)'
"$sdg" explain "$work/t3.jsonl" --edge 185 469 --points "$work/tori.xyz" --json >"$work/t3.json"
python3 - "$work/t3.json" <<'PY' && ok "Rule 3 kept, in JSON" || fail "Rule 3 kept, in JSON"
import json, sys
r = json.load(open(sys.argv[1]))["rule03"]
assert r["kept"] and r["condition1_holds"], r
d = r["deciding"]
assert d["quantity"] == "length" and d["relation"] == "<=" and d["threshold"] == "clustering_factormax", d
assert d["reference"] == "nbhd_average_length at 185" and abs(d["limit"] - 0.5455) < 1e-3, d
PY
"$sdg" reconstruct "$work/tori.xyz" -o "$work/t2.off" --trace "$work/t2.jsonl" --param clustering_factormax=2 --quiet >/dev/null
"$sdg" explain "$work/t2.jsonl" --edge 185 469 --points "$work/tori.xyz" --param clustering_factormax=2 >"$work/t2.txt"
expect "Rule 3 recomputed for the deleted edge agrees with the trace" "$work/t2.txt" \
  'at 185: \|ab\| = 0\.4001 > 2 × 0\.1818 = 0\.3637'
expect "Rule 3 recomputed: deleted" "$work/t2.txt" 'recomputed on SDG\(3\): deleted, condition 1 fails'

finish
