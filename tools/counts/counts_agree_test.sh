#!/usr/bin/env bash
# The pipeline's counts (sdg reconstruct's report, steps/step7_mesh_topology)
# and the checker's (sdg verify, verify/topology.cpp) are two implementations
# of one definition (docs/spec/mesh_counts.md). Usage:
#   counts_agree_test.sh meshes SDG_PIPELINE_COUNTS VERIFY_TESTDATA
#       every mesh of VERIFY_TESTDATA/counts.json: the pipeline's counts equal the expected ones
#   counts_agree_test.sh scans SDG DATA_DIR
#       the five scans: reconstruct's report and verify --points give the same counts
#       (exit 77, skipped, when DATA_DIR is absent)
set -u
mode=$1
fields="components boundary_loops bow_tie_vertices unused_points"
if [ "$mode" = meshes ]; then
  tool=$2 testdata=$3
  python3 - "$tool" "$testdata" "$fields" <<'PY'
import json, subprocess, sys
tool, testdata, fields = sys.argv[1], sys.argv[2], sys.argv[3].split()
failures = 0
for case in json.load(open(f"{testdata}/counts.json")):
    args = [tool, f"{testdata}/{case['mesh']}"] + ([f"{testdata}/{case['points']}"] if case["points"] else [])
    got = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
    bad = [f"{k}: pipeline {got[k]}, expected {case[k]}" for k in fields if got[k] != case[k]]
    print(("FAIL: " if bad else "ok: ") + case["mesh"] + (" with points" if case["points"] else "") + ("; ".join([""] + bad)))
    failures += bool(bad)
print(f"{sum(1 for _ in json.load(open(f'{testdata}/counts.json'))) - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)
PY
  exit $?
fi
sdg=$2 data=$3
if [ ! -d "$data/xyz" ]; then echo "SKIP: the scans folder $data is absent (SDG_DATA_DIR)"; exit 77; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0 passed=0
for scan in kitten oni elephant_vertices b9_training cube_pwn; do
  in="$data/xyz/$scan.xyz"
  "$sdg" reconstruct "$in" -o "$work/$scan.ply" --report "$work/$scan.report.json" --quiet >/dev/null 2>&1 ||
    { echo "FAIL: $scan: reconstruct failed"; failures=$((failures + 1)); continue; }
  "$sdg" verify "$work/$scan.ply" --points "$in" --json "$work/$scan.cert.json" --quiet >/dev/null 2>&1
  if python3 - "$work/$scan.report.json" "$work/$scan.cert.json" "$scan" <<'PY'
import json, sys
report, cert, scan = json.load(open(sys.argv[1]))["defects"], json.load(open(sys.argv[2]))["topology"], sys.argv[3]
pairs = {"pieces": "components", "boundary_loops": "boundary_loops", "bowtie_vertices": "bow_tie_vertices",
         "unused_points": "unused_points"}
bad = [f"{r}: reconstruct {report[r]}, verify {cert[v]}" for r, v in pairs.items() if report[r] != cert[v]]
print(("FAIL: " if bad else "ok: ") + scan + ": " + ("; ".join(bad) if bad else ", ".join(f"{r} {report[r]}" for r in pairs)))
sys.exit(1 if bad else 0)
PY
  then passed=$((passed + 1)); else failures=$((failures + 1)); fi
done
echo "$passed passed, $failures failed"
[ $failures -eq 0 ]
