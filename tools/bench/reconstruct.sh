#!/usr/bin/env bash
# Full `sdg reconstruct` (Steps 1-7) on sphere samples: the total time, peak
# memory and each step's share, from the --report JSON. Two samplings: the
# project's random sampler (sdg-sample sphere, seed 1) and an evenly spaced
# Fibonacci sphere (six decimals). One run each.
# Usage: tools/bench/reconstruct.sh [BUILD_DIR] [SIZES...]   (default 1000 10000)
set -euo pipefail
build=${1:-build}; shift || true
sizes=("$@"); [ ${#sizes[@]} -gt 0 ] || sizes=(1000 10000)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
printf '%-8s %-9s %-8s %-8s %-6s %-6s %s\n' sampling points total_s rss_MiB faces loops "share per step 1..7 (%)"
for n in "${sizes[@]}"; do
  "$build/sdg-sample" sphere "$n" --seed 1 -o "$work/random.xyz"
  awk -v n="$n" 'BEGIN { g = 3.14159265358979 * (3 - sqrt(5))
    for (i = 0; i < n; i++) { z = 1 - 2 * (i + 0.5) / n; r = sqrt(1 - z * z)
      printf "%.6f %.6f %.6f\n", r * cos(g * i), r * sin(g * i), z } }' >"$work/even.xyz"
  for s in random even; do
    /usr/bin/time -f "%M" -o "$work/rss" "$build/sdg" reconstruct "$work/$s.xyz" -o "$work/$s.ply" \
      --report "$work/$s.json" >/dev/null
    python3 - "$work/$s.json" "$s" "$n" "$(cat "$work/rss")" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
total = r["seconds"]
shares = " ".join("%.1f" % (100 * s["seconds"] / total) for s in r["stages"])
print("%-8s %-9s %-8.2f %-8.0f %-6d %-6d %s" % (sys.argv[2], sys.argv[3], total, int(sys.argv[4]) / 1024,
      r["mesh"]["faces"], r["mesh"]["boundary_loops"], shares))
PY
  done
done
