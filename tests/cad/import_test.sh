#!/usr/bin/env bash
# import_test.sh NSC CAD_CHECK MODEL: nsc import MODEL succeeds, converts every face, and the
# .inc passes cad_check (OpenCASCADE as the oracle, tests/cad/cad_check.cpp).
set -euo pipefail
nsc=$1 check=$2 model=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$nsc" import "$model" -o "$tmp/model.inc" 2>"$tmp/stderr" ||
  { echo "FAIL: nsc import exited $?"; cat "$tmp/stderr"; exit 1; }
cat "$tmp/stderr"
grep -q " 0 not converted" "$tmp/stderr" || { echo "FAIL: faces not converted"; exit 1; }
"$check" "$model" "$tmp/model.inc"
