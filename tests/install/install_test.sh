#!/usr/bin/env bash
# install_test.sh BUILD_DIR SOURCE_DIR: `cmake --install` into a temporary prefix gives a
# working nsc that finds its model library and its OpenImageIO module beside itself, with no
# -I, no environment and no source tree, from any folder, even after the prefix is moved.
set -euo pipefail
build=$1 src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
for f in bin/nsc share/nsc/stdlib/teapot.inc share/nsc/stdlib/nurbs.inc \
         share/man/man1/nsc.1.gz share/doc/nsc/README.md share/doc/nsc/docs/cli.md \
         share/doc/nsc/examples/teapot.nsc; do
  [ -e "$tmp/prefix/$f" ] || fail "not installed: $f"
done
for m in nsc_oiio.so nsc_osd.so nsc_exr.so; do
  [ -n "$(find "$tmp/prefix/lib" -name $m | head -n 1)" ] || fail "$m not installed under lib/"
done
# The CAD module, when this build has OpenCASCADE: installed, and found by an installed nsc.
if [ -e "$build/nsc_cad.so" ]; then
  [ -n "$(find "$tmp/prefix/lib" -name nsc_cad.so | head -n 1)" ] || fail "nsc_cad.so not installed under lib/"
  (cd "$tmp" && env -u NSC_CAD_MODULE "$tmp/prefix/bin/nsc" import \
     "$src/tests/data/cad/NIST_MBE_PMI_11.stp" -o "$tmp/part.inc" 2>/dev/null) ||
    fail "nsc import through the installed CAD module"
fi
[ ! -e "$tmp/prefix/share/nsc/stdlib/tests" ] || fail "stdlib/tests installed"
[ ! -e "$tmp/prefix/share/nsc/stdlib/tools" ] || fail "stdlib/tools installed"

mkdir -p "$tmp/scenes/mine" "$tmp/elsewhere"
cat >"$tmp/scenes/pot.nsc" <<'SCENE'
#include "teapot.inc"
camera { location <0, 3, -8> look_at <0, 1.2, 0> }
light_source { <-5, 8, -6> color rgb 1 }
object { Teapot pigment { color rgb <0.8, 0.3, 0.2> } }
SCENE
echo '#declare Mine = 1;' >"$tmp/scenes/mine/mine.inc"
printf '#include "mine.inc"\n#include "teapot.inc"\nobject { Teapot pigment { color rgb Mine } }\n' \
  >"$tmp/scenes/uses_mine.nsc"
echo '#include "no_such_file.inc"' >"$tmp/scenes/missing.nsc"

run() { (cd "$tmp/elsewhere" && env -u NSC_INCLUDE_PATH -u NSC_OIIO_MODULE -u NSC_OSD_MODULE -u NSC_EXR_MODULE "$@"); }
check_installed() {  # check_installed PREFIX
  local p=$1 out
  run "$p/bin/nsc" render "$tmp/scenes/pot.nsc" -o "$tmp/pot.png" --width 64 --height 48 --quiet ||
    fail "$p: render of a scene including teapot.inc"
  [ -s "$tmp/pot.png" ] || fail "$p: no image"
  # Other formats go through the module, found beside the installed executable.
  run "$p/bin/nsc" render "$tmp/scenes/pot.nsc" -o "$tmp/pot.tif" --width 32 --height 24 --quiet ||
    fail "$p: render to .tif through the installed OpenImageIO module"
  run "$p/bin/nsc" render "$tmp/scenes/pot.nsc" -o "$tmp/pot.exr" --width 32 --height 24 --quiet ||
    fail "$p: render to .exr through the installed OpenEXR module"
  # validate loads the installed OpenSubdiv module: the teapot's 32 patches are eligible.
  out=$(run "$p/bin/nsc" validate "$tmp/scenes/pot.nsc" --width 32 --height 24 2>&1) ||
    fail "$p: validate through the installed OpenSubdiv module: $out"
  grep -q "32 eligible surfaces" <<<"$out" || fail "$p: validate: $out"
  # The installed model library is searched, not the source tree's.
  out=$(run "$p/bin/nsc" check "$tmp/scenes/missing.nsc" 2>&1) && fail "$p: missing include accepted"
  grep -q "$p/share/nsc/stdlib" <<<"$out" || fail "$p: stdlib not searched: $out"
  ! grep -q "$src/stdlib" <<<"$out" || fail "$p: the source tree's stdlib is searched: $out"
  # -I and NSC_INCLUDE_PATH still add to the search path.
  run "$p/bin/nsc" check "$tmp/scenes/uses_mine.nsc" -I "$tmp/scenes/mine" ||
    fail "$p: -I not searched"
  (cd "$tmp/elsewhere" && NSC_INCLUDE_PATH="$tmp/scenes/mine" "$p/bin/nsc" check \
     "$tmp/scenes/uses_mine.nsc") || fail "$p: NSC_INCLUDE_PATH not searched"
  run "$p/bin/nsc" check "$tmp/scenes/uses_mine.nsc" 2>/dev/null &&
    fail "$p: mine.inc found without -I" || true
}
check_installed "$tmp/prefix"
# The installation is relocatable: nothing in it names the prefix it was installed to.
mv "$tmp/prefix" "$tmp/moved"
check_installed "$tmp/moved"
echo "install: ok"
