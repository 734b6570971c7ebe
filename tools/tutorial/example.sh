#!/usr/bin/env bash
# The example of docs/tutorial.md, written into DIR: an evenly sampled torus
# (sdg-sample even-torus 1200) and beside it a sphere (even-sphere 400, scaled
# by 0.6 to the torus's density, centred at x = 2.55), both deterministic:
# DIR/two.xyz, and sdg's run of it under the default parameters and reading
# set, DIR/two.off, DIR/stages/, DIR/trace.jsonl, DIR/reconstruct.txt (what
# reconstruct printed, the stage times left out).
# Usage: tools/tutorial/example.sh BUILD_DIR DIR
set -euo pipefail
build=$1 dir=$2
mkdir -p "$dir"
"$build/sdg-sample" even-torus 1200 -o "$dir/torus.xyz" >/dev/null
"$build/sdg-sample" even-sphere 400 -o "$dir/sphere.xyz" >/dev/null
{ cat "$dir/torus.xyz"; awk '{ printf "%.6f %.6f %.6f\n", 0.6 * $1 + 2.55, 0.6 * $2, 0.6 * $3 }' "$dir/sphere.xyz"; } >"$dir/two.xyz"
"$build/sdg" reconstruct "$dir/two.xyz" -o "$dir/two.off" --stages-dir "$dir/stages" --trace "$dir/trace.jsonl" --quiet |
  sed -E 's/, [0-9.e+-]+ s$//' >"$dir/reconstruct.txt"
