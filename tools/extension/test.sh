#!/usr/bin/env bash
# Installs the build tree BUILD into a scratch prefix, builds the extension
# example against it, and shows that the user-defined rule changes the result
# where it should: on the plane with a hole (Fig. 11) without border detection
# (Rule 13 disabled) the hole is closed by edges of 0.76 and more; a maximum
# edge length of 0.6 (the mesh's own edges are at most 0.52) keeps it open.
# Usage: test.sh BUILD EXTENSION_SOURCE POINTS
set -euo pipefail
build=$1 source=$2 points=$3
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$source" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
run() { "$work/build/sdg_max_edge_length" "$points" "$@"; }
default=$(run none); echo "default:                 $default"
closed=$(run none --disable rule13); echo "without Rule 13:         $closed"
kept=$(run 0.6 --disable rule13); echo "without Rule 13, L=0.6:  $kept"
loops() { sed -n 's/.* boundary_loops \([0-9]*\).*/\1/p' <<<"$1"; }
faces() { sed -n 's/^faces \([0-9]*\).*/\1/p' <<<"$1"; }
status=0
[ "$(loops "$default")" = 2 ] || { echo "FAIL: the default should keep the hole (2 boundary loops)"; status=1; }
[ "$(loops "$closed")" = 1 ] || { echo "FAIL: without Rule 13 the hole should close (1 boundary loop)"; status=1; }
[ "$(loops "$kept")" = 2 ] || { echo "FAIL: the maximum edge length should keep the hole open"; status=1; }
[ "$(faces "$kept")" = "$(faces "$default")" ] || { echo "FAIL: with L=0.6 the mesh should be the default one"; status=1; }
grep -q "refused_by_max_edge_length [1-9]" <<<"$kept" || { echo "FAIL: the rule refused nothing"; status=1; }
exit $status
