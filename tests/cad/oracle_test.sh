#!/usr/bin/env bash
# oracle_test.sh NSC CAD_ORACLE MODEL (NIST_MBE_PMI_11: a flat ring around the origin, about
# 32 mm across and 2 mm thick): the oracle's two answers on an import of it. Classify: every
# sample answered, both inside and outside found on a trimmed face. Depth: the ring seen
# face-on from 60 mm, its hole a miss at the centre, its body hit at 58-70 mm.
set -euo pipefail
nsc=$1 oracle=$2 model=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$nsc" import "$model" -o "$tmp/m.inc" 2>/dev/null
"$oracle" classify "$model" "$tmp/m.inc" 1 200 7 >"$tmp/c.txt"
[ "$(wc -l <"$tmp/c.txt")" -eq 200 ] || fail "classify answered $(wc -l <"$tmp/c.txt") of 200"
grep -q ' in$' "$tmp/c.txt" && grep -q ' out$' "$tmp/c.txt" || fail "classify: $(sort -k3 "$tmp/c.txt" | uniq -f2 -c)"
"$oracle" depth "$model" "$tmp/d.pfm" --width 32 --height 24 --location 0,0,-60 --look-at 0,0,0
python3 - "$tmp/d.pfm" <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read()
magic, size, scale, pixels = data.split(b"\n", 3)
w, h = map(int, size.split())
d = struct.unpack("<%df" % (w * h), pixels)
at = lambda x, y: d[(h - 1 - y) * w + x]  # y from the top
hits = sum(1 for v in d if v > 0)
assert 0.3 * w * h < hits < 0.8 * w * h, f"{hits} hits of {w * h}"
assert at(w // 2, h // 2) < 0, f"the ring's hole is hit at {at(w // 2, h // 2)}"
assert 58 < at(5, h // 2) < 70, f"the ring's body at depth {at(5, h // 2)}"
assert at(0, 0) < 0, "a corner is hit"
print(f"depth: {hits} hits of {w * h}, body at {at(5, h // 2):.4f}")
PY
