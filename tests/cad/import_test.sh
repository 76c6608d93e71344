#!/usr/bin/env bash
# import_test.sh NSC CAD_CHECK CAD_COMPARE MODEL: nsc import MODEL succeeds, converts every
# face, and the .inc passes cad_check (OpenCASCADE as the oracle, tests/cad/cad_check.cpp), the
# language reads the whole .inc, trims included (`nsc check`), and nsc's trim test agrees with
# BRepClass_FaceClassifier at 200 random (u,v) of every face (tests/cad/cad_compare.cpp).
set -euo pipefail
nsc=$1 check=$2 compare=$3 model=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$nsc" import "$model" -o "$tmp/model.inc" 2>"$tmp/stderr" ||
  { echo "FAIL: nsc import exited $?"; cat "$tmp/stderr"; exit 1; }
cat "$tmp/stderr"
grep -q " 0 not converted" "$tmp/stderr" || { echo "FAIL: faces not converted"; exit 1; }
"$check" "$model" "$tmp/model.inc"
name=$(sed -n 's/^#declare \([A-Za-z0-9_]*\) = union {$/\1/p' "$tmp/model.inc" | tail -1)
printf '#version 3.7;\n#include "model.inc"\nobject { %s }\n' "$name" >"$tmp/scene.pov"
"$nsc" check "$tmp/scene.pov" || { echo "FAIL: nsc check of the imported .inc"; exit 1; }
"$compare" classify "$model" "$tmp/model.inc" 200 7 || { echo "FAIL: nsc's trim test disagrees"; exit 1; }
