#!/usr/bin/env bash
# skip_test.sh GL_CHECK FAKE_OSMESA_DIR NSC: the skip mechanism itself can tell. Without OpenGL
# (a libOSMesa with no entry points first on LD_LIBRARY_PATH) gl_check says so, require.sh gl
# exits 77 with the reason instead of running the test, and nsc's seedmap falls back with a
# warning; every unmet need gives 77; met needs run the command and keep its status.
set -u
gl_check=$1 fake=$2 nsc=$3
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
failures=0
check() { local n=$1; shift; if "$@"; then :; else echo "FAIL: $n"; failures=$((failures + 1)); fi; }
status() { "$@" >/dev/null 2>&1; echo $?; }

check "gl_check passes with OpenGL" [ "$(status "$gl_check")" -eq 0 ]
check "gl_check fails without it" [ "$(LD_LIBRARY_PATH=$fake status "$gl_check")" -ne 0 ]
export NSC_GL_CHECK=$gl_check
check "gl met: the command runs" [ "$(status bash "$here/require.sh" gl -- true)" -eq 0 ]
check "gl met: its failure stays a failure" [ "$(status bash "$here/require.sh" gl -- false)" -eq 1 ]
out=$(LD_LIBRARY_PATH=$fake bash "$here/require.sh" gl -- touch "$tmp/ran" 2>&1); code=$?
check "gl unmet: exit 77" [ $code -eq 77 ]
check "gl unmet: the reason" grep -q "^SKIPPED: no OpenGL context" <<<"$out"
check "gl unmet: the command did not run" [ ! -e "$tmp/ran" ]
check "missing: exit 77" [ "$(status bash "$here/require.sh" "missing:X" -- true)" -eq 77 ]
check "cmd: unmet" [ "$(status bash "$here/require.sh" cmd:no-such-program-nsc -- true)" -eq 77 ]
check "unknown need is an error" [ "$(status bash "$here/require.sh" no-such-need -- true)" -eq 2 ]
# nsc itself without OpenGL: clip answers and the render says so.
scene=$tmp/patch.nsc
cat >"$scene" <<'SCENE'
camera { location <0, 0, -4> look_at 0 }
light_source { <0, 4, -4> color rgb 1 }
nurbs_patch { order <2, 2> size <2, 2> points { <-1, -1, 0>, <1, -1, 0>, <-1, 1, 0>, <1, 1, 0> } pigment { color rgb 1 } }
SCENE
err=$(LD_LIBRARY_PATH=$fake "$nsc" render "$scene" -o "$tmp/p.png" --width 16 --height 12 --quiet --nurbs-method seedmap 2>&1); code=$?
check "nsc without OpenGL renders" [ $code -eq 0 ]
check "nsc without OpenGL warns" grep -q "no OpenGL seed map" <<<"$err"
[ $failures -eq 0 ] && echo "skip mechanism: ok"
exit $((failures > 0))
