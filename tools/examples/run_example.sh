#!/usr/bin/env bash
# Runs one generated example of tools/examples/examples.tsv: samples it, reconstructs
# it (wall time measured), certifies the mesh with `sdg verify --points` and
# compares the topology with the truth (sdg-check-example). Prints the check's line
# preceded by the time. Extra arguments go to `sdg reconstruct` (e.g. --param k=v).
#   tools/examples/run_example.sh BUILD_DIR OUT_DIR NAME [reconstruct args...]
# Writes OUT_DIR/NAME.{xyz,ply,cert.json,line}. Exit 0 certified, 1 not, 2 error.
set -euo pipefail
build=$1 out=$2 name=$3
shift 3
source "$(dirname "$0")/example_row.sh"
example_row "$name"
mkdir -p "$out"
"$build/sdg-sample" "$shape" "$count" --seed "$seed" -o "$out/$name.xyz"
start=$(date +%s.%N)
"$build/sdg" reconstruct "$out/$name.xyz" -o "$out/$name.ply" "$@" >/dev/null
seconds=$(echo "$(date +%s.%N) $start" | awk '{printf "%.1f", $1 - $2}')
status=0
"$build/sdg" verify "$out/$name.ply" --points "$out/$name.xyz" --json "$out/$name.cert.json" >/dev/null || status=$?
[ $status -le 1 ] || { echo "run_example.sh: sdg verify failed ($status)" >&2; exit 2; }
status=0
line=$("$build/sdg-check-example" "$name" "$out/$name.cert.json" --components "$comps" --boundary-loops "$loops" \
  --genus "$genus" --orientable "$orientable") || status=$?
points=$(wc -l <"$out/$name.xyz")
echo "$line ($points points, ${seconds} s)" | tee "$out/$name.line"
exit $status
