#!/usr/bin/env bash
# No source or build file names an issue number or a design section outside
# the repository: comments state contracts and point at docs/spec.
#   check_issue_refs.sh DIR...      prints every such line, exits 1 when there is one
#   check_issue_refs.sh --self-test shows that such lines are caught
set -euo pipefail
pattern='\bissues? #?[0-9]+|\(#[0-9]+\)|DESIGN §|DESIGN\.md §'
if [ "${1:-}" = "--self-test" ]; then
  tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
  printf '// see issue 16\nint a;\n' > "$tmp/a.cpp"
  printf '# (#7) the bundles\n' > "$tmp/CMakeLists.txt"
  printf '// DESIGN §4\n' > "$tmp/b.hpp"
  out=$(bash "$0" "$tmp" || true)
  for f in a.cpp CMakeLists.txt b.hpp; do
    case "$out" in *"$f:1:"*) ;; *) echo "self-test: $f was not caught"; exit 1 ;; esac
  done
  printf '// the certificate the checker issues (docs/spec/certificate.md)\n' > "$tmp/a.cpp"
  rm "$tmp/CMakeLists.txt" "$tmp/b.hpp"
  bash "$0" "$tmp" >/dev/null || { echo "self-test: a line without an issue number was refused"; exit 1; }
  echo "self-test: issue numbers and design sections are caught"
  exit 0
fi
found=$(grep -rnIiE "$pattern" "$@" --include='*.cpp' --include='*.hpp' --include='*.h' --include='*.sh' \
          --include='*.py' --include='*.js' --include='*.cmake' --include='CMakeLists.txt' --exclude='check_issue_refs.sh' || true)
if [ -n "$found" ]; then echo "$found"; exit 1; fi
echo "no source or build file names an issue number"
