#!/usr/bin/env bash
# nsc render --tile I/N then nsc merge equals the whole render: the merged PNG byte for byte, the
# merged EXR (colour and AOVs) bit for bit, for every example scene with --spp 4 and AOVs; and
# merge refuses parts of another scene, other options or a missing tile, naming it.
set -u
nsc=$1; root=$(cd "$2" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
failures=0; passes=0
fail() { echo "FAIL: $*"; failures=$((failures+1)); }
size=(--width 53 --height 37 --spp 4 --threads 2 --quiet)   # tiles of 16 divide neither side
# Per scene one whole render (PNG, and the AOV file, which holds the colour floats too) and two
# EXR tiles with AOVs; one merge writes the PNG and the AOV file.
for scene in "$root"/examples/*.nsc; do
    name=$(basename "$scene" .nsc); d="$tmp/$name"; mkdir -p "$d"
    "$nsc" render "$scene" -o "$d/whole.png" --aov "$d/whole.aov.exr" "${size[@]}" || { fail "$name: whole render"; continue; }
    ok=1
    for i in 1 2; do
        "$nsc" render "$scene" -o "$d/t$i.exr" --aov "$d/t$i.aov.exr" --tile $i/2 "${size[@]}" || { ok=0; fail "$name: tile $i/2"; }
    done
    [[ $ok == 1 ]] || continue
    "$nsc" merge "$d"/t1.exr "$d"/t2.exr -o "$d/m.png" --aov "$d/m.aov.exr" --quiet || { fail "$name: merge"; continue; }
    cmp -s "$d/m.png" "$d/whole.png" || fail "$name: merged PNG differs from the whole render's"
    cmp -s "$d/m.aov.exr" "$d/whole.aov.exr" || fail "$name: merged AOVs differ from the whole render's"
    passes=$((passes+1))
done
# Anti-aliasing: a tile's pixels equal the whole render's although its edges cut POV-Ray's 32 x 32
# blocks (method 1 walks every block a tile meets) and method 2 shares corner samples across
# them. 75 x 50 in 2 x 2 tiles: the cuts at x 37 and y 25 lie inside blocks. EXR, so the floats
# are compared bit for bit.
aa_size=(--width 75 --height 50 --threads 2 --quiet)
aa_configs=("--aa 0.3 --aa-method 1 --jitter 0" "--aa 0.3 --aa-method 1 --jitter 1"
            "--aa 0.3 --aa-method 2 --aa-depth 3 --jitter 0" "--aa 0.3 --aa-method 2 --aa-depth 3 --jitter 1")
for name in teapot stdlib_shapes; do
    scene=$root/examples/$name.nsc
    for c in "${!aa_configs[@]}"; do
        read -r -a aa <<<"${aa_configs[$c]}"
        d=$tmp/aa-$name-$c; mkdir -p "$d"
        "$nsc" render "$scene" -o "$d/whole.exr" "${aa_size[@]}" "${aa[@]}" || { fail "$name ${aa[*]}: whole render"; continue; }
        ok=1
        for i in 1 2 3 4; do
            "$nsc" render "$scene" -o "$d/t$i.exr" --tile $i/4 "${aa_size[@]}" "${aa[@]}" || { ok=0; fail "$name ${aa[*]}: tile $i/4"; }
        done
        [[ $ok == 1 ]] || continue
        "$nsc" merge "$d"/t[1-4].exr -o "$d/m.exr" --quiet || { fail "$name ${aa[*]}: merge"; continue; }
        cmp -s "$d/m.exr" "$d/whole.exr" && passes=$((passes+1)) || fail "$name ${aa[*]}: merged tiles differ from the whole render"
    done
done

# A colour EXR alone.
d=$tmp/teapot
"$nsc" render "$root/examples/teapot.nsc" -o "$d/whole.exr" "${size[@]}" || fail "teapot: whole EXR"
"$nsc" merge "$d"/t1.exr "$d"/t2.exr -o "$d/m.exr" --quiet || fail "teapot: merge to EXR"
cmp -s "$d/m.exr" "$d/whole.exr" && passes=$((passes+1)) || fail "teapot: merged EXR differs from the whole render's"
# An EXR part records where it lies: its data window inside the whole image's display window.
windows=$(python3 - "$d/t2.exr" <<'PY'
import struct, sys
d = open(sys.argv[1], 'rb').read()
for name in (b'dataWindow', b'displayWindow'):
    at = d.find(name + b'\x00box2i\x00') + len(name) + 11
    print(*struct.unpack('<4i', d[at:at + 16]), end=' ')
PY
)
[[ $windows == "26 0 52 36 0 0 52 36 " ]] || fail "tile 2/2's EXR windows are '$windows'"

# PNG parts (8-bit codes copied), a split of 4 and a --region among them.
scene=$root/examples/teapot.nsc; d=$tmp/png; mkdir -p "$d"
"$nsc" render "$scene" -o "$d/whole.png" "${size[@]}"
for i in 1 2 3; do "$nsc" render "$scene" -o "$d/t$i.png" --tile $i/4 "${size[@]}" || fail "png tile $i/4"; done
"$nsc" merge "$d"/t1.png "$d"/t2.png "$d"/t3.png -o "$d/m.png" 2>"$d/err"
rc=$?
[[ $rc == 65 ]] && grep -q "missing tiles: 4/4 (26,18,53,37)" "$d/err" || fail "a missing tile is not named (exit $rc: $(cat "$d/err"))"
"$nsc" render "$scene" -o "$d/r4.png" --region 26,18,53,37 "${size[@]}" || fail "region render"
"$nsc" merge "$d"/t1.png "$d"/t2.png "$d"/t3.png "$d"/r4.png.json -o "$d/m.png" --quiet || fail "merge of PNG parts"
cmp -s "$d/m.png" "$d/whole.png" && passes=$((passes+1)) || fail "merged PNG parts differ from the whole render"
# POV-Ray's +SR +SC (fractions: row floor(0.5 * 37) = 18, column 26 on) are the same region.
"$nsc" render "$scene" -o "$d/p4.png" "${size[@]}" +SR0.5 +SC0.5 || fail "render with +SR +SC"
cmp -s "$d/p4.png" "$d/r4.png" || fail "+SR0.5 +SC0.5 differs from --region 26,18,53,37"
"$nsc" merge "$d"/t1.png "$d"/t2.png "$d"/t3.png "$d"/p4.png -o "$d/mp.png" --quiet || fail "merge with a +SR +SC part"
cmp -s "$d/mp.png" "$d/whole.png" && passes=$((passes+1)) || fail "merged +SR +SC part differs from the whole render"

# Refusals: other options, another scene, overlapping parts.
"$nsc" render "$scene" -o "$d/o4.png" --tile 4/4 "${size[@]}" --spp 2
"$nsc" merge "$d"/t1.png "$d"/t2.png "$d"/t3.png "$d"/o4.png -o "$d/x.png" 2>"$d/err"
[[ $? == 65 ]] && grep -q "rendered with other options" "$d/err" || fail "parts of other options merged: $(cat "$d/err")"
"$nsc" render "$root/examples/duck.nsc" -o "$d/s4.png" --tile 4/4 "${size[@]}"
"$nsc" merge "$d"/t1.png "$d"/t2.png "$d"/t3.png "$d"/s4.png -o "$d/x.png" 2>"$d/err"
[[ $? == 65 ]] && grep -q "a part of the scene" "$d/err" || fail "parts of another scene merged: $(cat "$d/err")"
cp "$scene" "$d/edited.nsc"; echo "// an edit" >> "$d/edited.nsc"
"$nsc" render "$d/edited.nsc" -o "$d/e1.png" --tile 1/4 "${size[@]}"
sed -i "s|$d/edited.nsc|$scene|" "$d/e1.png.json"   # the same path, other text
"$nsc" merge "$d"/e1.png "$d"/t2.png "$d"/t3.png "$d"/r4.png -o "$d/x.png" 2>"$d/err"
[[ $? == 65 ]] && grep -q "other scene text" "$d/err" || fail "parts of other scene text merged: $(cat "$d/err")"
"$nsc" merge "$d"/t1.png "$d"/t2.png "$d"/t3.png "$d"/r4.png "$d"/r4.png -o "$d/x.png" 2>"$d/err"
[[ $? == 65 ]] || fail "a part named twice was merged"
[[ ! -e "$d/x.png" ]] || fail "a refused merge wrote its output"
cp "$d/t1.png" "$d/t1.before"
"$nsc" merge "$d"/t1.png "$d"/t2.png "$d"/t3.png "$d"/r4.png -o "$d/t1.png" 2>"$d/err"
[[ $? == 74 ]] && grep -q "it is a part" "$d/err" && cmp -s "$d/t1.png" "$d/t1.before" || fail "a merge replaced one of its parts: $(cat "$d/err")"

echo "$passes passed, $failures failed"
[[ $failures -eq 0 && $passes -gt 0 ]]
