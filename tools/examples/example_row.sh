# Sourced by run_example.sh and explain_failure.sh: example_row NAME sets the
# fields of NAME's row of examples.tsv (shape count seed size comps loops genus
# orientable) or exits 2 naming the calling script.
example_row() {
  local table row
  table="$(dirname "${BASH_SOURCE[0]}")/examples.tsv"
  row=$(awk -F'\t' -v n="$1" '$1 == n' "$table")
  [ -n "$row" ] || { echo "$(basename "$0"): no example '$1' in $table" >&2; exit 2; }
  IFS=$'\t' read -r _ shape count seed size comps loops genus orientable <<<"$row"
}
