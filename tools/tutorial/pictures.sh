#!/usr/bin/env bash
# Regenerates the pictures of docs/tutorial.md (docs/images/tutorial/) from a
# generated example: two evenly sampled spheres (sdg-sample even-two-spheres
# 1000, deterministic), so that every step has something to show. Also prints
# the explanations the tutorial quotes. Usage: tools/tutorial/pictures.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${1:-build}"
out=docs/images/tutorial
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/sdg-sample" even-two-spheres 1000 -o "$work/two.xyz"
"$build/sdg" reconstruct "$work/two.xyz" -o "$work/two.off" --stages-dir "$work/stages" --trace "$work/trace.jsonl"
mkdir -p "$out"
"$build/sdg" render "$work/stages" -o "$out" --size 720x480 --fill 1
deleted=$(grep '"step":4' "$work/trace.jsonl" | grep '"verdict":"rejected"' | head -1 |
          sed -E 's/.*"candidate":\[([0-9]+),([0-9]+)\].*/\1 \2/')
echo "--- sdg explain trace.jsonl --edge $deleted"
"$build/sdg" explain "$work/trace.jsonl" --edge $deleted
echo "--- sdg explain trace.jsonl --point 0"
"$build/sdg" explain "$work/trace.jsonl" --point 0 --points "$work/two.xyz"
"$build/sdg-afsr" "$work/two.xyz" "$work/afsr.off" >/dev/null 2>&1
echo "--- sdg diff two.off afsr.off"
"$build/sdg" diff "$work/two.off" "$work/afsr.off" --points "$work/two.xyz" --trace "$work/trace.jsonl" | head -12 || true
