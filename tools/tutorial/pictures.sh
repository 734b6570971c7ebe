#!/usr/bin/env bash
# Regenerates the pictures of docs/tutorial.md (docs/images/tutorial/) from its
# example (tools/tutorial/example.sh: a torus and a sphere, deterministic), so
# that every step has something to show. Also prints the explanations the
# tutorial quotes (tools/tutorial/tutorial_test.sh checks them against the text).
# Usage: tools/tutorial/pictures.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${1:-build}"
out=docs/images/tutorial
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tools/tutorial/example.sh "$build" "$work"
cat "$work/reconstruct.txt"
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
