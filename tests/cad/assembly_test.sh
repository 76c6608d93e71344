#!/usr/bin/env bash
# assembly_test.sh NSC MAKE_ASSEMBLY CAD_CHECK: STEP files written by OpenCASCADE at test time.
# The assembly: one #declare per distinct part (named from the file), the assembly a union of
# placed instances (the moved and the turned box), the colours as textures, the top-level
# object named by --name. The plate: REVERSED faces mirrored, judged by cad_check, in STEP and
# in IGES. The shapes: a sphere, a torus, a cone, a surface of revolution and one of extrusion.
set -euo pipefail
nsc=$1 make=$2 check=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$make" "$tmp/fixture.stp" "$tmp/plate.stp" "$tmp/plate.igs" "$tmp/shapes.stp"

"$nsc" import "$tmp/fixture.stp" -o "$tmp/fixture.inc" --name Fixture 2>"$tmp/err" ||
  { cat "$tmp/err"; fail "import of the assembly"; }
grep -q "2 part(s), 3 placed, 9 face(s): 9 written" "$tmp/err" || { cat "$tmp/err"; fail "summary"; }
inc=$(cat "$tmp/fixture.inc")
[ "$(grep -c '^#declare' <<<"$inc")" -eq 4 ] || fail "expected 4 declarations (2 parts, the assembly, the top)"
grep -q '^#declare Fixture_Block = union {' <<<"$inc" || fail "part Block not declared"
grep -q '^#declare Fixture_Pin = union {' <<<"$inc" || fail "part Pin not declared"
grep -q '^#declare Fixture = union {' <<<"$inc" || fail "top-level object not named by --name"
grep -q '^  object { Fixture_Block }$' <<<"$inc" || fail "the box in place"
grep -q '^  object { Fixture_Block matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 100, 0, 0> texture { pigment { rgb <0, 0, 1> } } }$' <<<"$inc" ||
  fail "the moved box's placement and its blue"
# A quarter turn about z: x goes to y, y to -x (POV-Ray's matrix takes the rows of the map's
# transpose); the 1e-16 residues of cos(pi/2) are written as they are.
grep -qE '^  object \{ Fixture_Pin matrix <[-0-9.e]+, 1, 0, -1, [-0-9.e]+, 0, 0, 0, 1, 0, 0, 0> \}$' \
  <<<"$inc" || fail "the turned pin's placement"
grep -q '^  texture { pigment { rgb <1, 0, 0> } }$' <<<"$inc" || fail "the pin's red colour"
grep -q '^    texture { pigment { rgb <0, 1, 0> } }$' <<<"$inc" || fail "the pin's green side face"

# The language reads all of it: trims, unions, placements, colours.
nsc_check() {  # INC NAME
    printf '#version 3.7;\n#include "%s"\nobject { %s }\n' "$(basename "$1")" "$2" >"$tmp/scene.pov"
    "$nsc" check "$tmp/scene.pov" || fail "nsc check of $(basename "$1")"
}
nsc_check "$tmp/fixture.inc" Fixture

"$nsc" import "$tmp/fixture.stp" -o "$tmp/plain.inc" --no-color 2>/dev/null || fail "--no-color"
! grep -q pigment "$tmp/plain.inc" || fail "--no-color still writes textures"
"$nsc" import "$tmp/fixture.stp" -o "$tmp/scaled.inc" --scale 0.1 2>/dev/null || fail "--scale"
grep -q "millimetre times 0.10000000000000001 (--scale)" "$tmp/scaled.inc" || fail "--scale header"
grep -q 'matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 10, 0, 0>' "$tmp/scaled.inc" || fail "--scale placement"

"$nsc" import "$tmp/plate.stp" -o "$tmp/plate.inc" 2>"$tmp/err" || fail "import of the plate"
[ "$(grep -c 'reversed (u mirrored)' "$tmp/plate.inc")" -ge 1 ] || fail "no REVERSED face in the plate"
"$check" "$tmp/plate.stp" "$tmp/plate.inc"
nsc_check "$tmp/plate.inc" plate

# The same plate in IGES trimmed surfaces: the hole is a surface of revolution whose loop runs
# along its seam from 2pi to a rounding error below 0.
"$nsc" import "$tmp/plate.igs" -o "$tmp/plate_iges.inc" 2>"$tmp/err" ||
  { cat "$tmp/err"; fail "import of the IGES plate"; }
! grep -q warning "$tmp/err" || { cat "$tmp/err"; fail "warnings on the IGES plate"; }
"$check" "$tmp/plate.igs" "$tmp/plate_iges.inc"
nsc_check "$tmp/plate_iges.inc" plate
# Every analytic kind, converted exactly (cad_check: on the original surfaces, normals outward).
"$nsc" import "$tmp/shapes.stp" -o "$tmp/shapes.inc" 2>"$tmp/err" ||
  { cat "$tmp/err"; fail "import of the analytic shapes"; }
for kind in sphere torus cone revolution extrusion plane; do
  grep -q "// face [0-9]*: $kind" "$tmp/shapes.inc" || fail "no $kind face among the shapes"
done
"$check" "$tmp/shapes.stp" "$tmp/shapes.inc"
nsc_check "$tmp/shapes.inc" shapes
echo "assembly, placements, colours, --scale, --no-color, reversed faces, analytic kinds as expected"
