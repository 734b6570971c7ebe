#!/bin/sh
# The checker is independent of the pipeline: a file under verify/ may include,
# of src/sdg, only the headers of the reader library (the readers, the decimal
# conversion, the input error and the point set). Prints each offending line.
# usage: include_test.sh VERIFY_DIR
dir=$1
allowed='sdg/io/(raw_mesh|input_error|decimal|point_set)\.hpp'
files=$(find "$dir" -name '*.cpp' -o -name '*.hpp')
[ -n "$files" ] || { echo "no sources under $dir"; exit 1; }
bad=$(grep -HnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]sdg/' $files | grep -vE "[<\"]$allowed[>\"]")
if [ -n "$bad" ]; then
  echo "verify/ includes src/sdg headers outside the reader library:"
  echo "$bad"
  exit 1
fi
echo "verify/ includes only the reader library of src/sdg"
