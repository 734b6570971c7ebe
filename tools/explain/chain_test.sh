#!/usr/bin/env bash
# "Never considered" told with its causal chain (cli/explain_chain.hpp), on
# Fig. 11's plane with a hole: the face 0 2 15 has no edge pair in Step 7's
# queue because its edges 0–2 and 2–15 never appeared; 0–2 would have been
# the closing edge of the pair at 1 (1–2, 1–0), which Rule 13 refused at
# trace line 726 (157.49° > 120°), and 2–15 needs 0–2 first. Text, JSON and diff.
# And on two unit squares 9 apart (docs/figures' Figure 6, left): the face
# 0 2 6 lacks 2–6, the side of Step 6's quadrilateral of 0–2 and 4–6 that was
# never tested because Rule 8 refused the other side, 0–4.
set -u
sdg=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/../testlib.sh"
xyz=$src/fixtures/ablation/fig11_plane_with_hole.xyz
"$sdg" reconstruct "$xyz" -o "$work/default.off" --trace "$work/default.jsonl" --quiet >/dev/null
"$sdg" reconstruct "$xyz" -o "$work/no13.off" --disable rule13 --quiet >/dev/null
"$sdg" explain "$work/default.jsonl" --face 0 2 15 --points "$xyz" >"$work/face.txt"
expect "the summary names the upstream refusal" "$work/face.txt" \
  '^face 0 2 15: never considered: .*upstream, 0–2: the Step 7 edge pairs that would have closed it were refused: Rule 13 \(Edge Pair/Angle\) ×1'
expect "the other missing edge waits for the first" "$work/face.txt" \
  'upstream, 2–15: no decision of any step proposed it; the edge pair at 0 that would close it needs 0–2, missing too'
expect "the refusing pair, with its deciding number" "$work/face.txt" \
  '^    \[trace line 726\] Step 7, Rule 13 \(Edge Pair/Angle\): refused the edge pair at 1 \(1–2, 1–0\);.*edge_pair_angle = 157\.49° at 1 > 120° \(edgepair_anglemax\)'
"$sdg" explain "$work/default.jsonl" --face 0 2 15 --json >"$work/face.json"
python3 - "$work/face.json" <<'PY' && ok "the chain in JSON" || fail "the chain in JSON"
import json, sys
s = json.load(open(sys.argv[1]))
chains = {tuple(c["edge"]): c for c in s["chain"]}
assert set(chains) == {(0, 2), (2, 15)}, chains.keys()
c = chains[(0, 2)]
assert [e["line"] for e in c["step7_closing"]] == [726] and c["step7_closing_refused"] == {"Rule 13 (Edge Pair/Angle)": 1}, c
assert c["steps1_6"] == [] and chains[(2, 15)]["step7_closing"] == [], chains
PY
"$sdg" diff "$work/no13.off" "$work/default.off" --points "$xyz" --trace "$work/default.jsonl" >"$work/diff.txt"
expect "diff tells the chain too" "$work/diff.txt" '^  0 2 15: never considered: .*upstream, 0–2: the Step 7 edge pairs that would have closed it were refused'
# An inserted face has no chain.
"$sdg" explain "$work/default.jsonl" --face 0 1 16 --json >"$work/inserted.json"
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); assert 'chain' not in s or s['chain'] == [], s" "$work/inserted.json" &&
  ok "no chain for a face that has edge pairs" || fail "no chain for a face that has edge pairs"
squares=$src/docs/figures/inputs/fig06l_rule03_graph_clustering.xyz
"$sdg" reconstruct "$squares" -o "$work/squares.off" --trace "$work/squares.jsonl" --quiet >/dev/null
"$sdg" explain "$work/squares.jsonl" --face 0 2 6 --points "$squares" >"$work/squares.txt"
expect "a quadrilateral refused at its other side" "$work/squares.txt" \
  'upstream, 2–6: a side of the Step 6 quadrilateral of 0–2 and 4–6, whose other side 0–4 Rule 8 \(Object\) refused \[trace line 19\]'
expect "the refusal listed under the edge" "$work/squares.txt" \
  '^    \[trace line 19\] Step 6, Rule 8 \(Object\): rejected edge 0–4; witness objects 0–4'
finish
