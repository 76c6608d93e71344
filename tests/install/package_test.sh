#!/usr/bin/env bash
# package_test.sh BUILD_DIR: `cpack -G DEB` builds a .deb whose Depends name the libraries nsc
# loads (OSMesa, which it dlopen()s, included), whose files are the installed layout, whose
# Depends apt can resolve here, and whose nsc, unpacked, renders a scene that includes
# teapot.inc with no -I. (Installing it on a fresh Debian 12 is tests/install/fresh_debian.sh.)
set -euo pipefail
build=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cpack -G DEB -B "$tmp/pkg" --config "$build/CPackConfig.cmake" >"$tmp/cpack.log" 2>&1 ||
  { cat "$tmp/cpack.log"; fail "cpack"; }
deb=$(ls "$tmp"/pkg/nsc_*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for lib in libosmesa6 libopenimageio libopenexr libosdcpu libstdc++6 zlib1g; do
  grep -q "$lib" <<<"$depends" || fail "Depends lacks $lib"
done
[ "$(dpkg-deb -f "$deb" Package)" = nsc ] || fail "package name"
files=$(dpkg-deb -c "$deb")
for f in ./usr/bin/nsc ./usr/share/nsc/stdlib/teapot.inc ./usr/share/man/man1/nsc.1.gz \
         ./usr/share/doc/nsc/README.md; do
  grep -q " $f\$" <<<"$files" || fail "the package lacks $f"
done
for m in nsc_oiio.so nsc_osd.so nsc_exr.so; do
  grep -q "/nsc/$m\$" <<<"$files" || fail "the package lacks $m"
done
apt-get install -s -qq "$deb" >"$tmp/apt.log" 2>&1 ||
  { cat "$tmp/apt.log"; fail "apt cannot resolve the Depends"; }
dpkg-deb -x "$deb" "$tmp/root"
cat >"$tmp/pot.nsc" <<'SCENE'
#include "teapot.inc"
camera { location <0, 3, -8> look_at <0, 1.2, 0> }
light_source { <-5, 8, -6> color rgb 1 }
object { Teapot pigment { color rgb <0.8, 0.3, 0.2> } }
SCENE
(cd "$tmp" && env -u NSC_INCLUDE_PATH -u NSC_OIIO_MODULE "$tmp/root/usr/bin/nsc" render pot.nsc \
   -o pot.png --width 64 --height 48 --quiet) || fail "the packaged nsc cannot render teapot.inc"
[ -s "$tmp/pot.png" ] || fail "no image"
echo "package: ok ($(basename "$deb"), $(du -k "$deb" | cut -f1) kB)"
