#!/usr/bin/env bash
# Calibration sweep (docs/spec/parameters.md): one parameter at a time
# around the defaults, each set scored by the number of generated examples
# (tools/examples/examples.tsv: size small or fails, i.e. the small evenly
# spaced and Poisson-disk random ones; uniform random samples cannot be
# certified, docs/gallery.md) that
# certify with their true topology (tools/examples/run_example.sh). Runs the
# examples one after the other (-j1). Prints one table row per set.
#   tools/calibrate/sweep.sh [BUILD_DIR] [OUT_DIR] [SET...]   (SET: "name=value ...", "" = defaults)
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${1:-build}" out="${2:-out/calibrate}"
mapfile -t examples < <(awk -F'\t' '!/^#/ && ($5 == "small" || $5 == "fails") {print $1}' tools/examples/examples.tsv)
sets=(
  ""
  "leaf_srch_len_factmax=1.5" "leaf_srch_len_factmax=3"
  "clustering_factormax=1.5" "clustering_factormax=3"
  "path_conn_factormax=1.5" "path_conn_factormax=3"
  "ring_classifier_percentagemax=10" "ring_classifier_percentagemax=30"
  "quadri_edge_anglemin=10" "quadri_edge_anglemin=25"
  "leaf_search_cone_angle=120"
)
[ $# -ge 3 ] && sets=("${@:3}")
echo "| change from the defaults | certified of ${#examples[@]} | failing |"
echo "|---|---|---|"
for set in "${sets[@]}"; do
  args=()
  for assignment in $set; do args+=(--param "$assignment"); done
  passed=0 failing=()
  for e in "${examples[@]}"; do
    if tools/examples/run_example.sh "$build" "$out/${set:-defaults}" "$e" "${args[@]}" >/dev/null 2>&1; then
      passed=$((passed + 1))
    else
      failing+=("$e")
    fi
  done
  echo "| ${set:-(defaults)} | $passed | ${failing[*]:-none} |"
done
