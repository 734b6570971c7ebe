#!/usr/bin/env bash
# The pictures of docs/gallery.md's "Pictures" section (docs/gallery/*.png),
# each from its example of examples.tsv with the parameters and reading set
# its caption states: the default parameters and the default (`paper`)
# reading set, except the two legacy failures, rendered with --profile legacy
# (under `paper` both certify). 640x520, sdg render's default view.
# Usage: tools/examples/gallery_pictures.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${1:-build}"
. tools/examples/example_row.sh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
picture() {  # NAME STAGES(comma list: points,1..6,mesh) [sdg args...]
  local name=$1 stages=$2
  shift 2
  example_row "$name"
  local args=()
  [[ $shape == even-* ]] || args=(--seed "$seed")
  "$build/sdg-sample" "$shape" "$count" "${args[@]}" -o "$work/$name.xyz" >/dev/null
  local stage_args=()
  for s in ${stages//,/ }; do stage_args+=(--stage "$s"); done
  rm -rf "$work/out"
  "$build/sdg" render "$work/$name.xyz" -o "$work/out" --size 640x520 "${stage_args[@]}" "$@" >/dev/null
  for png in "$work/out"/*.png; do cp "$png" "docs/gallery/$name-$(basename "$png")"; done
  echo "docs/gallery/$name-*.png: $(ls "$work/out" | tr '\n' ' ')"
}
picture cup-pd-sparse points,1,2,3,4,5,6,mesh
picture even-linked-tori mesh
picture even-head mesh
picture even-mobius mesh
picture plane-hole-pd mesh
picture even-cube mesh
picture cube-pd mesh --profile legacy
picture torus-pd-sparse mesh --profile legacy
picture linked-tori-pd mesh
