#!/usr/bin/env bash
# End-to-end checks of `sdg` on bad and good input (docs/spec/input.md, README "Using it"):
# every bad input exits with status 2, prints one error line naming the file,
# and leaves no output file; permuting the input lines gives the same EMST and
# the same mesh (sdg sorts its input into the canonical order first, so this
# checks that sort end to end; that the steps themselves do not depend on the
# order is a property on unsorted data, proptests/pipeline_properties.cpp).
# Every run whose output is compared must exit 0: two failed runs would
# otherwise compare equal.
set -u
sdg=$1 sample=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0 passed=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Runs a command whose output a check uses; a non-zero exit status is a
# failure of the check NAME (stderr shown), and the command returns 1.
run_ok() {  # name command [args...]
  local name=$1; shift
  local status=0
  "$@" >"$work/run.out" 2>"$work/run.err" || status=$?
  if [ $status -ne 0 ]; then fail "$name: exit status $status of $(basename "$1") ${2:-}: $(head -3 "$work/run.err")"; return 1; fi
}

expect_rejected() {  # name file [extra args...]
  local name=$1 file=$2; shift 2
  rm -f "$work/out.obj"
  [ $# -eq 0 ] && set -- --upto 1
  "$sdg" reconstruct "$file" -o "$work/out.obj" "$@" >"$work/stdout" 2>"$work/stderr"
  local status=$?
  if [ $status -ne 2 ]; then fail "$name: exit status $status, expected 2"; return; fi
  if [ -e "$work/out.obj" ]; then fail "$name: output file written"; return; fi
  if ! grep -q "^sdg: error: " "$work/stderr"; then fail "$name: no error message"; return; fi
  if [ "$(wc -l <"$work/stderr")" -ne 1 ]; then fail "$name: message is not one line"; return; fi
  if ls "$work" | grep -q '\.tmp\.'; then fail "$name: temporary file left"; return; fi
  echo "ok: $name -> $(cat "$work/stderr")"
  passed=$((passed + 1))
}

printf '0 0 0\n1 0 0\n0 1 0\n' >"$work/good.xyz"
expect_rejected "missing file" "$work/none.xyz"
: >"$work/empty.xyz"; expect_rejected "empty file" "$work/empty.xyz"
printf '# only a comment\n\n' >"$work/blank.xyz"; expect_rejected "no points" "$work/blank.xyz"
printf '0 0 0\n1 x 0\n0 1 0\n' >"$work/token.xyz"; expect_rejected "non-numeric token" "$work/token.xyz"
printf '0 0 0\n1 nan 0\n0 1 0\n' >"$work/nan.xyz"; expect_rejected "NaN" "$work/nan.xyz"
printf '0 0 0\n1 inf 0\n0 1 0\n' >"$work/inf.xyz"; expect_rejected "Inf" "$work/inf.xyz"
printf '0 0 0\n1 0\n0 1 0\n' >"$work/cols.xyz"; expect_rejected "too few columns" "$work/cols.xyz"
printf '0 0 0 1 1 1\n1 0 0\n0 1 0 1 1 1\n' >"$work/cols2.xyz"; expect_rejected "inconsistent columns" "$work/cols2.xyz"
printf '0 0 0\n0 0 0\n1 1 1\n' >"$work/two.xyz"; expect_rejected "fewer than 3 distinct points" "$work/two.xyz"
printf '0 0 0\n1 0 0\n0 1 0\n' >"$work/points.txt"; expect_rejected "unknown extension" "$work/points.txt"
printf 'ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n' \
  >"$work/short.ply"; expect_rejected "PLY count larger than data" "$work/short.ply"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float128 x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n' \
  >"$work/type.ply"; expect_rejected "unsupported PLY property type" "$work/type.ply"
{ printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n'
  head -c 20 /dev/zero; } >"$work/trunc.ply"; expect_rejected "truncated binary PLY" "$work/trunc.ply"
printf 'OFF\n5 0 0\n0 0 0\n1 0 0\n0 1 0\n' >"$work/short.off"; expect_rejected "OFF count larger than data" "$work/short.off"
expect_rejected "unknown parameter" "$work/good.xyz" --upto 1 --param no_such_thing=1
expect_rejected "out-of-range parameter" "$work/good.xyz" --upto 1 --param edge_overlay_anglemin=200
expect_rejected "stage out of range" "$work/good.xyz" --upto 9
printf '{"edge_overlay_anglemin": [1]}' >"$work/bad.json"
expect_rejected "bad parameter file" "$work/good.xyz" --upto 1 --params "$work/bad.json"
# Stage 7: the full reconstruction of a triangle writes that one face.
if "$sdg" reconstruct "$work/good.xyz" -o "$work/mesh.off" >/dev/null 2>&1 &&
   [ "$(sed -n 2p "$work/mesh.off")" = "3 1 0" ]; then
  echo "ok: full reconstruction writes the mesh"; passed=$((passed + 1))
else
  fail "full reconstruction: no mesh with one face"
fi

# Duplicates are merged with a warning that counts them.
printf '0 0 0\n1 0 0\n0 0 0\n0 1 0\n1 0 0\n' >"$work/dup.xyz"
if "$sdg" reconstruct "$work/dup.xyz" --upto 1 -o "$work/dup.obj" 2>"$work/stderr" >/dev/null &&
   grep -q "2 exact duplicate point(s) merged" "$work/stderr"; then
  echo "ok: duplicates merged with a count"; passed=$((passed + 1))
else fail "duplicates: $(cat "$work/stderr")"; fi

# Binary PLY (big endian doubles) reads the same points as the text file.
{ printf 'ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nend_header\n'
  for v in "0 0 0" "1 0 0" "0 1 0"; do
    for c in $v; do if [ "$c" = 1 ]; then printf '\x3f\xf0\x00\x00\x00\x00\x00\x00'; else printf '\x00\x00\x00\x00\x00\x00\x00\x00'; fi; done
    printf '\x07'
  done; } >"$work/big.ply"
if run_ok "binary PLY" "$sdg" reconstruct "$work/big.ply" --upto 1 -o "$work/big.obj" &&
   run_ok "binary PLY" "$sdg" reconstruct "$work/good.xyz" --upto 1 -o "$work/good.obj"; then
  if cmp -s <(grep -v '^#' "$work/big.obj") <(grep -v '^#' "$work/good.obj"); then
    echo "ok: binary big-endian PLY equals text"; passed=$((passed + 1))
  else fail "binary PLY differs from text"; fi
fi

# A connected sample: --stages-dir writes sdg1.obj with n-1 edges, and the mesh.
if run_ok "sample" "$sample" sphere 500 --seed 7 -o "$work/sphere.xyz" &&
   run_ok "stages" "$sdg" reconstruct "$work/sphere.xyz" --stages-dir "$work/stages" -o "$work/mesh.obj"; then
  edges=$(grep -c '^l ' "$work/stages/sdg1.obj")
  if [ "$edges" -eq 499 ]; then echo "ok: sdg1.obj has n-1 = 499 edges"; passed=$((passed + 1))
  else fail "sdg1.obj has $edges edges, expected 499"; fi
fi

# Permuting the input lines gives the same EMST and the same mesh (compared as
# coordinate pairs and triples).
edge_set() {  # obj -> sorted "coordsA | coordsB" lines
  awk '/^v /{v[++n]=$2" "$3" "$4} /^l /{a=v[$2]; b=v[$3]; if (a > b) {t=a; a=b; b=t}; print a" | "b}' "$1" | sort
}
face_set() {  # obj -> sorted "coordsA | coordsB | coordsC" lines, corners sorted
  awk '/^v /{v[++n]=$2" "$3" "$4}
       /^f /{a=v[$2]; b=v[$3]; c=v[$4]
             if (a > b) {t=a; a=b; b=t}; if (b > c) {t=b; b=c; c=t}; if (a > b) {t=a; a=b; b=t}
             print a" | "b" | "c}' "$1" | sort
}
shuf --random-source=<(yes) "$work/sphere.xyz" >"$work/shuffled.xyz"
if [ -s "$work/stages/sdg1.obj" ] &&
   run_ok "permutation" "$sdg" reconstruct "$work/shuffled.xyz" --stages-dir "$work/shuffled" -o "$work/shuffled.obj"; then
  if cmp -s <(edge_set "$work/stages/sdg1.obj") <(edge_set "$work/shuffled/sdg1.obj"); then
    echo "ok: permuted input gives the same EMST"; passed=$((passed + 1))
  else fail "permuted input gives a different EMST"; fi
  face_set "$work/mesh.obj" >"$work/faces.txt"
  face_set "$work/shuffled.obj" >"$work/shuffled_faces.txt"
  if [ -s "$work/faces.txt" ] && cmp -s "$work/faces.txt" "$work/shuffled_faces.txt"; then
    echo "ok: permuted input gives the same mesh ($(grep -c '^f ' "$work/mesh.obj") faces)"; passed=$((passed + 1))
  else fail "permuted input gives a different (or an empty) mesh"; fi
fi

# The closing pass's note names the rules that hold when one is disabled.
if run_ok "sample for the closing pass" "$sample" sphere 1000 --seed 1 -o "$work/closing.xyz" &&
   run_ok "closing pass, Rule 12 disabled" "$sdg" reconstruct "$work/closing.xyz" -o "$work/closing.obj" \
     --profile closed-surface --disable rule12 --trace "$work/closing.jsonl" --quiet; then
  if grep -q 'closing pass (beyond the paper): Rule 13 lifted, Rule 3 on its new edges, Rules 1, 2, 9, 10, 11 and 14 hold' "$work/closing.jsonl" &&
     ! grep -q 'every other rule holds' "$work/closing.jsonl"; then
    echo "ok: the closing pass's note names the rules in force"; passed=$((passed + 1))
  else fail "the closing pass's note claims a disabled rule or lacks the rules in force"; fi
fi

echo "$passed passed, $failures failed"
[ $failures -eq 0 ]
