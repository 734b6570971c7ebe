#!/usr/bin/env bash
# Step 1 benchmark: times the EMST (and the exact Delaunay triangulation's
# share of it) on uniform sphere samples of 10^5 and 10^6 points, 3 runs each,
# and prints the median. Usage: tools/bench/step1.sh [BUILD_DIR] [SIZES...]
set -euo pipefail
build=${1:-build}; shift || true
sizes=("$@"); [ ${#sizes[@]} -gt 0 ] || sizes=(100000 1000000)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
printf '%-9s %-10s %-10s %-10s %-12s %s\n' points step1_s delaunay_s kruskal_s peak_rss_MiB runs
for n in "${sizes[@]}"; do
  "$build/sdg-sample" sphere "$n" --seed 1 -o "$work/s.xyz"
  : >"$work/runs"
  for run in 1 2 3; do
    /usr/bin/time -f "%M" -o "$work/rss" "$build/sdg-bench-step1" "$work/s.xyz" >"$work/out"
    read -r _ _ _ _ _ _ _ delaunay _ _ _ total _ rest <"$work/out"
    echo "$total $delaunay $(cat "$work/rss")" >>"$work/runs"
  done
  t=$(awk '{print $1}' "$work/runs" | median); d=$(awk '{print $2}' "$work/runs" | median)
  m=$(awk '{print $3}' "$work/runs" | median)
  printf '%-9s %-10s %-10s %-10s %-12s 3\n' "$n" "$t" "$d" "$(echo "$t $d" | awk '{printf "%.2f", $1-$2}')" \
    "$(echo "$m" | awk '{printf "%.0f", $1/1024}')"
done
