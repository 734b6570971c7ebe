#!/usr/bin/env bash
# Build step of the viewer (tools/CMakeLists.txt): installs the pinned npm
# libraries of package-lock.json into BUILD_DIR (npm ci, only when the lock
# changed) and inlines them with viewer.js/.css into BUILD_DIR/viewer_template.html.
# Offline-tolerant for a user: when npm cannot reach the registry it says so
# and the build goes on without the viewer (`sdg view` then names the problem,
# and tools/test lists the browser test as skipped). Under CI (CI=true) that
# fails the build instead: CI must build and test the viewer.
# Usage: assemble.sh BUILD_DIR
set -u
src="$(cd "$(dirname "$0")" && pwd)"
out="$1"
mkdir -p "$out"
if ! cmp -s "$src/package-lock.json" "$out/package-lock.json" || [ ! -d "$out/node_modules/gl-matrix" ]; then
  cp "$src/package.json" "$src/package-lock.json" "$out/"
  if ! (cd "$out" && npm ci --no-audit --no-fund --fetch-retries=1 --fetch-timeout=30000 >npm.log 2>&1); then
    rm -f "$out/package-lock.json" "$out/viewer_template.html"
    echo "tools/viewer: npm ci failed (no access to the npm registry?), see $out/npm.log;" \
         "sdg view is unavailable until the build runs again with the registry reachable" >&2
    tail -5 "$out/npm.log" >&2
    if [ "${CI:-}" = true ]; then echo "tools/viewer: CI=true: failing the build" >&2; exit 1; fi
    exit 0
  fi
fi
node "$src/build.js" "$out/node_modules" "$out/viewer_template.html.tmp" && mv "$out/viewer_template.html.tmp" "$out/viewer_template.html"
