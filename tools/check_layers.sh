#!/usr/bin/env bash
# The layers of src/sdg include downward only (docs/architecture.md, "Layers").
#   check_layers.sh SRC_DIR       SRC_DIR = the src/ folder
#   check_layers.sh --self-test   shows that upward includes are caught
# Prints every include of an sdg/ header that a file's layer may not use and
# exits 1 when there is one. Test files (*.test.cpp) may also include the
# test builders of sdg/testing/; outside rules/ and defs/ they may read their
# inputs through io/ and run the pipeline (sdg/*.hpp) to get their input.
set -euo pipefail
if [ "${1:-}" = "--self-test" ]; then
  tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
  mkdir -p "$tmp/sdg/rules" "$tmp/sdg/defs" "$tmp/sdg/core"
  echo '#include "sdg/steps/step1_emst.hpp"' > "$tmp/sdg/rules/a.hpp"
  echo '#include "sdg/io/writers.hpp"' > "$tmp/sdg/defs/b.cpp"
  echo '#include "sdg/graph/sdg.hpp"' > "$tmp/sdg/core/c.hpp"
  out=$(bash "$0" "$tmp" || true)
  for f in rules/a.hpp defs/b.cpp core/c.hpp; do
    case "$out" in *"$f:1:"*) ;; *) echo "self-test: $f was not caught"; exit 1 ;; esac
  done
  echo '#include "sdg/core/face.hpp"' > "$tmp/sdg/rules/a.hpp"; rm "$tmp/sdg/defs/b.cpp" "$tmp/sdg/core/c.hpp"
  bash "$0" "$tmp" >/dev/null || { echo "self-test: a downward include was refused"; exit 1; }
  echo "self-test: upward includes are caught, downward ones pass"
  exit 0
fi
src="$1"
# layer -> the layers its files may include (itself first)
declare -A allowed=(
  [exact]="exact"
  [core]="core exact"
  [graph]="graph core exact"
  [io]="io graph core exact"
  [spatial]="spatial core exact"
  [defs]="defs spatial graph core exact"
  [rules]="rules defs spatial graph core exact"
  [steps]="steps rules defs spatial graph core exact"
  [testing]="testing io rules defs spatial graph core exact"
  [top]="steps rules defs spatial graph io core exact top"
)
bad=0
while IFS= read -r file; do
  rel="${file#"$src"/sdg/}"
  case "$rel" in */*) layer="${rel%%/*}" ;; *) layer=top ;; esac
  if [ -z "${allowed[$layer]+x}" ]; then echo "$rel: no layer '$layer' in tools/check_layers.sh"; bad=1; continue; fi
  ok=" ${allowed[$layer]} "
  case "$rel" in *.test.cpp)
    ok="$ok testing "
    case "$layer" in rules | defs) ;; *) ok="$ok io top " ;; esac ;;
  esac
  while IFS=: read -r line include; do
    target="${include#sdg/}"
    case "$target" in */*) to="${target%%/*}" ;; *) to=top ;; esac
    case "$ok" in *" $to "*) ;; *) echo "$rel:$line: a $layer file includes $include ($to/ is not below $layer/)"; bad=1 ;; esac
  done < <(grep -n -o -E '^#include "sdg/[^"]+"' "$file" | sed -E 's/#include "([^"]+)"/\1/')
done < <(find "$src/sdg" -name '*.hpp' -o -name '*.cpp' | sort)
[ $bad -eq 0 ] && echo "every include of src/sdg runs down the layers"
exit $bad
