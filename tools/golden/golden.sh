#!/usr/bin/env bash
# Byte-identity harness for behaviour-preserving changes: run it with the
# build before and after the change, then compare.
#   tools/golden/golden.sh BUILD_DIR OUT_DIR [SDG ARGS...]   stages, mesh, trace, report for every input
#   tools/golden/golden.sh --compare DIR_A DIR_B             cmp every file; prints differing files; exit 1 on any
# SDG ARGS go to every `sdg reconstruct` (e.g. --profile legacy to compare
# with a build from before the reading sets). Inputs: the committed bundles'
# inputs, the real scans of ../shared/data (SDG_DATA_DIR; left out when
# absent), uniform random samples, spheres of 10^4 and 10^5 points. Reports
# are compared without their timings. About 5 minutes on 2 cores.
set -euo pipefail
if [ "${1:-}" = "--compare" ]; then
  a="$2" b="$3" bad=0
  while IFS= read -r f; do
    if ! cmp -s "$a/$f" "$b/$f"; then echo "DIFFERS: $f"; bad=1; fi
  done < <(cd "$a" && find . -type f ! -name '*.log' ! -name '*.time' | sort)
  [ $bad -eq 0 ] && echo "all $(cd "$a" && find . -type f ! -name '*.log' ! -name '*.time' | wc -l) files identical"
  exit $bad
fi
build="$(realpath "$1")" out="$2"
shift 2
extra=("$@")
repo="$(cd "$(dirname "$0")/../.." && pwd)"
mkdir -p "$out/in"
data="${SDG_DATA_DIR:-$repo/../shared/data}/xyz"
inputs=()
for b in "$repo"/fixtures/certified/*/; do
  n=$(basename "$b"); [ -f "$b/input.xyz" ] && { cp "$b/input.xyz" "$out/in/bundle-$n.xyz"; inputs+=("bundle-$n"); }
done
for s in kitten oni elephant_vertices b9_training cube_pwn; do
  [ -f "$data/$s.xyz" ] && { ln -sf "$data/$s.xyz" "$out/in/$s.xyz"; inputs+=("$s"); }
done
for spec in "sphere 1000" "torus 1000" "cube 600" "linked-tori 620" "mobius 1500" "cup 2600" "head 1500"; do
  set -- $spec; [ -f "$out/in/u-$1.xyz" ] || "$build/sdg-sample" "$1" "$2" --seed 1 -o "$out/in/u-$1.xyz" >/dev/null; inputs+=("u-$1")
done
for n in 10000 100000; do
  [ -f "$out/in/sphere-$n.xyz" ] || "$build/sdg-sample" sphere $n --seed 1 -o "$out/in/sphere-$n.xyz" >/dev/null; inputs+=("sphere-$n")
done
for name in "${inputs[@]}"; do
  d="$out/$name"; mkdir -p "$d/stages"
  trace=(--trace "$d/trace.jsonl"); [ "$name" = sphere-100000 ] && trace=()
  /usr/bin/time -f "%e s %M KB" -o "$d/run.time" "$build/sdg" reconstruct "$out/in/$name.xyz" -o "$d/mesh.ply" \
     --stages-dir "$d/stages" "${trace[@]}" --report "$d/report.json" --threads 2 "${extra[@]}" > "$d/run.log" 2>&1 || echo "FAILED: $name"
  # the report holds timings and the paths of this run: keep only the decisions
  python3 - "$d/report.json" "$(realpath "$out")" <<'PY'
import json,sys
p, out = sys.argv[1], sys.argv[2]; r=json.load(open(p))
def strip(o):
    if isinstance(o,dict): return {k:strip(v) for k,v in o.items() if 'second' not in k and 'time' not in k}
    if isinstance(o,list): return [strip(v) for v in o]
    if isinstance(o,str): return o.replace(out, "OUT")
    return o
json.dump(strip(r),open(p,'w'),indent=1,sort_keys=True)
PY
  echo "$name $(cat "$d/run.time")"
done
