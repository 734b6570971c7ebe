#!/usr/bin/env bash
# The corpus workflow (tools/corpus/Snakefile) on five small inputs, with the
# float implementation of Steps 1-2 as the other implementation: the run
# completes and its summary lists a verdict per input (the grid departs, the
# Poisson-disk samples are identical); a second run does nothing; after one
# input is added to the folder, only its bundle, certificate and comparison
# and the summary run.
set -u
sdg=$(realpath "$1") sample=$(realpath "$2") here=$(realpath "$3")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/../testlib.sh"
expect_show="tail -30"
command -v snakemake >/dev/null || { echo "FAIL: snakemake is not installed (tools/setup installs it)"; exit 1; }

mkdir -p "$work/in"
for seed in 1 2 3; do "$sample" pd-sphere 200 --seed "$seed" -o "$work/in/pd-sphere-$seed.xyz"; done
"$sample" pd-torus 200 --seed 1 -o "$work/in/pd-torus.xyz"
"$sample" grid 49 -o "$work/in/grid.xyz"
run() {
  snakemake -s "$here/Snakefile" -d "$work/out" --cores 2 --config inputs="$work/in" sdg="$sdg" \
    impl="/usr/bin/python3 $here/../conformance/float_steps12.py {in} {outdir}" >"$1" 2>&1
}

run "$work/run1.log" && ok "first run completes" || fail "first run: $(tail -20 "$work/run1.log")"
rows=$(tail -n +2 "$work/out/summary.tsv" | wc -l)
[ "$rows" -eq 5 ] && ok "summary: 5 rows" || fail "summary: $rows rows"
expect "summary: the grid departs at SDG(1)" "$work/out/summary.tsv" $'^grid\t49\t48\t.*\t(valid|invalid)\tdifferent\tSDG\\(1\\): edge '
for name in pd-sphere-1 pd-sphere-2 pd-sphere-3 pd-torus; do
  expect "summary: $name identical" "$work/out/summary.tsv" $'^'"$name"$'\t.*\t(valid|invalid)\tidentical\t$'
done
expect "summary: Markdown" "$work/out/summary.md" '^\| grid \| 49 \|'

run "$work/run2.log" && ok "second run completes" || fail "second run"
expect "second run does nothing" "$work/run2.log" 'Nothing to be done'

"$sample" pd-sphere 200 --seed 4 -o "$work/in/pd-sphere-4.xyz"
run "$work/run3.log" && ok "third run completes" || fail "third run"
jobs=$(grep -E '^rule (bundle|certify|conform|summary):' -A4 "$work/run3.log" | grep -cE '^rule ')
new=$(grep -E '^    wildcards: name=pd-sphere-4$' -c "$work/run3.log")
[ "$jobs" -eq 4 ] && [ "$new" -eq 3 ] && ok "a new input: only its three jobs and the summary run" ||
  fail "third run ran $jobs jobs, $new for the new input: $(grep -E '^rule |wildcards' "$work/run3.log")"
rows=$(tail -n +2 "$work/out/summary.tsv" | wc -l)
[ "$rows" -eq 6 ] && ok "summary: 6 rows" || fail "summary after the new input: $rows rows"

finish
