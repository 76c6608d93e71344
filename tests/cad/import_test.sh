#!/usr/bin/env bash
# import_test.sh NSC CAD_CHECK MODEL: nsc import MODEL succeeds, converts every face, and the
# .inc passes cad_check (OpenCASCADE as the oracle, tests/cad/cad_check.cpp). Until the language
# reads trims, the rest of the .inc is checked by `nsc check` with the trimmed_by blocks removed.
set -euo pipefail
nsc=$1 check=$2 model=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$nsc" import "$model" -o "$tmp/model.inc" 2>"$tmp/stderr" ||
  { echo "FAIL: nsc import exited $?"; cat "$tmp/stderr"; exit 1; }
cat "$tmp/stderr"
grep -q " 0 not converted" "$tmp/stderr" || { echo "FAIL: faces not converted"; exit 1; }
"$check" "$model" "$tmp/model.inc"
name=$(sed -n 's/^#declare \([A-Za-z0-9_]*\) = union {$/\1/p' "$tmp/model.inc" | tail -1)
python3 "$(dirname "$0")/strip_trims.py" "$tmp/model.inc" "$tmp/untrimmed.inc"
printf '#version 3.7;\n#include "untrimmed.inc"\nobject { %s }\n' "$name" >"$tmp/scene.pov"
"$nsc" check "$tmp/scene.pov" || { echo "FAIL: nsc check of the .inc without its trims"; exit 1; }
