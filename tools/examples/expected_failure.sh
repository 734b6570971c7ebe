#!/usr/bin/env bash
# The examples of size `fails` in examples.tsv (docs/gallery.md, "Where it
# fails") as expected failures: each must still not certify, with the verdict
# recorded in expected_failures.tsv (sdg-check-example's found/truth line), so
# that a fix (it certifies) or a further breakage (another verdict) is noticed.
#   tools/examples/expected_failure.sh BUILD_DIR OUT_DIR NAME    # one test (CTest "example (expected failure): NAME")
#   tools/examples/expected_failure.sh --update BUILD_DIR [OUT_DIR]
#       rewrites expected_failures.tsv from the current build (after a deliberate
#       change of the output, e.g. new default readings); review the diff, commit.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
table="$here/expected_failures.tsv"

verdict() {  # BUILD OUT NAME: sets found (the found/truth line, without name, count and time) and status
  local line
  status=0
  line=$(bash "$here/run_example.sh" "$1" "$2" "$3") || status=$?
  line=${line% (*}  # drop " (N points, T s)"
  line=${line#FAILED    }
  line=${line#CERTIFIED }
  found=${line#"$3: "}
}

if [ "${1:-}" = "--update" ]; then
  build=$2 out=${3:-$(mktemp -d)}
  {
    echo "# The verdict of every example of size \`fails\` in examples.tsv, as sdg-check-example prints"
    echo "# it (found/truth). Checked by CTest \"example (expected failure): NAME\"; rewritten by"
    echo "# tools/examples/expected_failure.sh --update BUILD_DIR after a deliberate change of the output."
    awk -F'\t' '!/^#/ && $5 == "fails" {print $1}' "$here/examples.tsv" | while read -r name; do
      verdict "$build" "$out" "$name"
      [ "$status" -eq 1 ] || { echo "expected_failure.sh: $name exits $status (0: it certifies now; move it to size small in examples.tsv)" >&2; exit 1; }
      printf '%s\t%s\n' "$name" "$found"
    done
  } >"$table.tmp"
  mv "$table.tmp" "$table"
  echo "expected_failure.sh: $table rewritten"
  exit 0
fi

build=$1 out=$2 name=$3
expected=$(awk -F'\t' -v n="$name" '$1 == n {print $2}' "$table")
[ -n "$expected" ] || { echo "FAIL: no recorded verdict for $name in $table (run: $0 --update $build)"; exit 1; }
verdict "$build" "$out" "$name"
if [ "$status" -eq 0 ]; then
  echo "FAIL: $name certifies now. If that is a fix: change its size from fails to small in examples.tsv, run"
  echo "  $0 --update $build, and update docs/gallery.md"
  exit 1
fi
[ "$status" -eq 1 ] || { echo "FAIL: $name: run_example.sh exit status $status"; exit 1; }
if [ "$found" != "$expected" ]; then
  echo "FAIL: $name fails differently than recorded:"
  echo "  recorded: $expected"
  echo "  now:      $found"
  echo "If the change is intended: $0 --update $build (then review and commit expected_failures.tsv)"
  exit 1
fi
echo "ok: $name still fails as recorded: $found"
