#!/usr/bin/env bash
# Installs the build tree BUILD into a scratch prefix, then configures, builds
# and runs the consumer project against it. Usage: test.sh BUILD CONSUMER_SOURCE
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$source" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/sdg_consumer"
