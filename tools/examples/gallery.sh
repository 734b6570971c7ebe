#!/usr/bin/env bash
# The gallery's table (docs/gallery.md): every example of tools/examples/examples.tsv
# (or the names given), reconstructed by sdg with the default parameters and by
# CGAL's Advancing Front Surface Reconstruction (sdg-afsr) on the same points, in
# the same run; each mesh certified by `sdg verify --points` and compared with
# the truth by sdg-check-example. One markdown row per example; run -j1.
#   tools/examples/gallery.sh [BUILD_DIR] [OUT_DIR] [NAME...]
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${1:-build}" out="${2:-out/gallery}"
shift $(( $# < 2 ? $# : 2 ))
names=("$@")
[ ${#names[@]} -gt 0 ] || mapfile -t names < <(awk -F'\t' '!/^#/ {print $1}' tools/examples/examples.tsv)
[ ! -f "$build/CMakeCache.txt" ] || cmake --build "$build" --target sdg sdg_sample sdg_check_example sdg_afsr >/dev/null
summary() {  # the check's line without the verdict word and the name
  sed -E 's/^(CERTIFIED|FAILED) +[^:]+: //; s/ \([0-9]+ points, [0-9.]+ s\)$//' <<<"$1"
}
echo "| example | points | sdg s | sdg: found/truth | sdg certified | AFSR s | AFSR: found/truth | AFSR certified |"
echo "|---|---|---|---|---|---|---|---|"
for name in "${names[@]}"; do
  row=$(awk -F'\t' -v n="$name" '$1 == n' tools/examples/examples.tsv)
  IFS=$'\t' read -r _ _ _ _ _ comps loops genus orientable <<<"$row"
  sdg_line=$(tools/examples/run_example.sh "$build" "$out" "$name" || true)
  sdg_seconds=$(sed -E 's/.*, ([0-9.]+) s\)$/\1/' <<<"$sdg_line")
  points=$(wc -l <"$out/$name.xyz")
  start=$(date +%s.%N)
  "$build/sdg-afsr" "$out/$name.xyz" "$out/$name.afsr.off" >/dev/null
  afsr_seconds=$(echo "$(date +%s.%N) $start" | awk '{printf "%.1f", $1 - $2}')
  "$build/sdg" verify "$out/$name.afsr.off" --points "$out/$name.xyz" --json "$out/$name.afsr.cert.json" >/dev/null || true
  afsr_line=$("$build/sdg-check-example" "$name" "$out/$name.afsr.cert.json" --components "$comps" \
    --boundary-loops "$loops" --genus "$genus" --orientable "$orientable" || true)
  echo "| $name | $points | $sdg_seconds | $(summary "$sdg_line") | $([[ $sdg_line == CERTIFIED* ]] && echo yes || echo **no**) | $afsr_seconds | $(summary "$afsr_line") | $([[ $afsr_line == CERTIFIED* ]] && echo yes || echo no) |"
done
