#!/usr/bin/env bash
# From a failing example of tools/examples/examples.tsv to `sdg explain` on its
# first defect (docs/gallery.md, "Where it fails, and why"): samples the example,
# reconstructs it with the default parameters and --trace, certifies the mesh with
# `sdg verify --points` and explains the first defect verify reports: a bow-tie
# vertex (non_manifold_vertex) or a point missing from the mesh with --point, else
# (extra boundary loops, no violation) the first border edge of the mesh (an edge
# of one face) with --edge. Nothing here decides anything: it only picks what to ask.
#   tools/examples/explain_failure.sh BUILD_DIR OUT_DIR NAME [--point V | --edge A B | --face A B C]
# An explicit query replaces the automatic one. Writes OUT_DIR/NAME.{xyz,ply,jsonl}.
# Exit 0 explained (or nothing to explain: the mesh is valid), 2 error.
set -euo pipefail
build=$1 out=$2 name=$3
shift 3
source "$(dirname "$0")/example_row.sh"
example_row "$name"
mkdir -p "$out"
xyz="$out/$name.xyz" ply="$out/$name.ply" trace="$out/$name.jsonl"
"$build/sdg-sample" "$shape" "$count" --seed "$seed" -o "$xyz"
"$build/sdg" reconstruct "$xyz" -o "$ply" --trace "$trace" >/dev/null
echo "\$ sdg verify $name.ply --points $name.xyz"
status=0
report=$("$build/sdg" verify "$ply" --points "$xyz") || status=$?
[ $status -le 1 ] || { echo "explain_failure.sh: sdg verify failed ($status)" >&2; exit 2; }
echo "$report"
query=("$@")
if [ ${#query[@]} -eq 0 ]; then
  vertex=$(sed -nE 's/^  non_manifold_vertex: .*"vertex":([0-9]+).*/\1/p' <<<"$report")
  point=$(sed -nE 's/^  interpolation_missing_point: .*"point":([0-9]+).*/\1/p' <<<"$report")
  if [ -n "$vertex" ]; then
    query=(--point "$vertex")
  elif [ -n "$point" ]; then
    query=(--point "$point")
  else  # the first edge (in face order) with exactly one face: a border edge
    border=$(awk 'h && NF > 3 { for (i = 2; i <= 4; ++i) { a = $i; b = $(i % 3 + 2); k = a < b ? a " " b : b " " a;
                                if (!(k in n)) order[m++] = k; ++n[k] } }
                  /^end_header/ { h = 1 }
                  END { for (i = 0; i < m; ++i) if (n[order[i]] == 1) { print order[i]; exit } }' "$ply")
    [ -n "$border" ] || { echo "no bow-tie vertex, missing point or border edge to explain"; exit 0; }
    read -r a b <<<"$border"
    query=(--edge "$a" "$b")
  fi
fi
echo
echo "\$ sdg explain $name.jsonl ${query[*]} --points $name.xyz"
"$build/sdg" explain "$trace" "${query[@]}" --points "$xyz"
