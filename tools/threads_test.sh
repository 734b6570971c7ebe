#!/usr/bin/env bash
# Determinism across thread counts and runs (docs/performance.md): `sdg reconstruct` with
# --threads 1, --threads 2 and --threads 2 again must write byte-identical
# stages, mesh and trace, on a random and an evenly spaced sample (both reach
# Steps 6 and 7, where candidates are evaluated in parallel).
# Usage: threads_test.sh SDG SDG_SAMPLE
set -euo pipefail
sdg=$1 sample=$2
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
"$sample" sphere 1500 --seed 7 -o "$work/random.xyz" >/dev/null
"$sample" even-torus 1500 -o "$work/even.xyz" >/dev/null
for input in random even; do
  for run in t1 t2 t2again; do
    threads=${run//[!0-9]/}
    out="$work/$input-$run"
    "$sdg" reconstruct "$work/$input.xyz" -o "$out.ply" --stages-dir "$out" --trace "$out.jsonl" \
      --threads "$threads" >/dev/null
  done
  for run in t2 t2again; do
    diff -r "$work/$input-t1" "$work/$input-$run" >/dev/null || { echo "FAIL: $input stages differ (t1 vs $run)"; exit 1; }
    cmp -s "$work/$input-t1.ply" "$work/$input-$run.ply" || { echo "FAIL: $input mesh differs (t1 vs $run)"; exit 1; }
    cmp -s "$work/$input-t1.jsonl" "$work/$input-$run.jsonl" || { echo "FAIL: $input trace differs (t1 vs $run)"; exit 1; }
  done
  [ -s "$work/$input-t1.jsonl" ] && [ -s "$work/$input-t1/sdg6.obj" ] || { echo "FAIL: $input: no trace or stages"; exit 1; }
  echo "ok: $input: 1 thread, 2 threads and a second 2-thread run are byte-identical"
done
