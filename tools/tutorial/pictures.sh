#!/usr/bin/env bash
# Regenerates the pictures of docs/tutorial.md (docs/images/tutorial/) from a
# generated example, so that every step has something to show: an evenly
# sampled torus (sdg-sample even-torus 1200) and beside it a sphere
# (even-sphere 400, scaled by 0.6 to the torus's density, centred at x = 2.55),
# both deterministic. Also prints the explanations the tutorial quotes.
# Usage: tools/tutorial/pictures.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${1:-build}"
out=docs/images/tutorial
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/sdg-sample" even-torus 1200 -o "$work/torus.xyz"
"$build/sdg-sample" even-sphere 400 -o "$work/sphere.xyz"
{ cat "$work/torus.xyz"; awk '{ printf "%.6f %.6f %.6f\n", 0.6 * $1 + 2.55, 0.6 * $2, 0.6 * $3 }' "$work/sphere.xyz"; } >"$work/two.xyz"
"$build/sdg" reconstruct "$work/two.xyz" -o "$work/two.off" --stages-dir "$work/stages" --trace "$work/trace.jsonl"
mkdir -p "$out"
"$build/sdg" render "$work/stages" -o "$out" --size 720x480 --fill 1 --view -70,30
deleted=$(grep '"step":4' "$work/trace.jsonl" | grep '"verdict":"rejected"' | head -1 |
          sed -E 's/.*"candidate":\[([0-9]+),([0-9]+)\].*/\1 \2/')
echo "--- sdg explain trace.jsonl --edge $deleted"
"$build/sdg" explain "$work/trace.jsonl" --edge $deleted
echo "--- sdg explain trace.jsonl --point 0"
"$build/sdg" explain "$work/trace.jsonl" --point 0 --points "$work/two.xyz"
"$build/sdg-afsr" "$work/two.xyz" "$work/afsr.off" >/dev/null 2>&1
echo "--- sdg diff two.off afsr.off"
"$build/sdg" diff "$work/two.off" "$work/afsr.off" --points "$work/two.xyz" --trace "$work/trace.jsonl" || true
