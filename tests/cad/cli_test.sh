#!/usr/bin/env bash
# cli_test.sh NSC DATA: nsc import's command line. A malformed model exits 65 with a message,
# a missing one 74, bad options 2; and only `nsc import` maps OpenCASCADE: the executable does
# not link it, and a render never loads the CAD module.
set -euo pipefail
nsc=$1 data=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
expect() {  # expect CODE PATTERN ARGS...: nsc ARGS exits CODE and says PATTERN on stderr
  local code=$1 pattern=$2; shift 2
  set +e; "$nsc" "$@" >"$tmp/out" 2>"$tmp/err"; local rc=$?; set -e
  [ "$rc" -eq "$code" ] || { cat "$tmp/err"; fail "nsc $* exited $rc, expected $code"; }
  grep -q -- "$pattern" "$tmp/err" || { cat "$tmp/err"; fail "nsc $*: no '$pattern'"; }
}
echo "this is not STEP" >"$tmp/garbage.stp"
head -c 4000 "$data/NIST_MBE_PMI_11.stp" >"$tmp/truncated.stp"
printf 'ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n' >"$tmp/empty.stp"
echo "junk" >"$tmp/junk.igs"
expect 65 "not a readable STEP file" import "$tmp/garbage.stp" -o "$tmp/a.inc"
expect 65 "error:" import "$tmp/truncated.stp" -o "$tmp/a.inc"
expect 65 "error:" import "$tmp/empty.stp" -o "$tmp/a.inc"
expect 65 "error: .*junk.igs" import "$tmp/junk.igs" -o "$tmp/a.inc"
expect 65 "not a STEP" import "$data/SOURCE.md" -o "$tmp/a.inc"
[ ! -e "$tmp/a.inc" ] || fail "a failed import left an output file"
expect 74 "cannot read" import "$tmp/missing.stp" -o "$tmp/a.inc"
expect 2 "no output file" import "$data/NIST_MBE_PMI_11.stp"
expect 2 "no model file" import -o "$tmp/a.inc"
expect 2 "not an identifier" import "$data/NIST_MBE_PMI_11.stp" -o "$tmp/a.inc" --name 1x
expect 2 "positive" import "$data/NIST_MBE_PMI_11.stp" -o "$tmp/a.inc" --scale -1
# An nsc without its module beside it says so (exit 70).
mkdir "$tmp/bin" && cp "$nsc" "$tmp/bin/nsc"
set +e; "$tmp/bin/nsc" import "$data/NIST_MBE_PMI_11.stp" -o "$tmp/a.inc" 2>"$tmp/err"; rc=$?; set -e
[ "$rc" -eq 70 ] && grep -q "cannot load the CAD import module" "$tmp/err" ||
  { cat "$tmp/err"; fail "nsc without nsc_cad.so exited $rc"; }
# The default name is the file's stem; stdout stays empty (OpenCASCADE's progress silenced).
"$nsc" import "$data/NIST_MBE_PMI_11.stp" -o "$tmp/n.inc" >"$tmp/out" 2>/dev/null
[ ! -s "$tmp/out" ] || fail "import printed on stdout: $(head -3 "$tmp/out")"
grep -q '^#declare NIST_MBE_PMI_11 = union {' "$tmp/n.inc" || fail "default name"
# nsc itself does not link OpenCASCADE, and a render does not load the module.
! ldd "$nsc" | grep -q 'libTK' || fail "nsc links OpenCASCADE"
printf '#version 3.7;\ncamera { location <0,0,-3> look_at 0 }\nsphere { 0, 1 pigment { rgb 1 } }\n' \
  >"$tmp/s.pov"
if command -v strace >/dev/null; then
  strace -f -e trace=openat -o "$tmp/trace" "$nsc" render "$tmp/s.pov" -o "$tmp/s.png" \
    --width 8 --height 8 --quiet >/dev/null 2>&1 || fail "render"
  ! grep -q 'nsc_cad.so\|libTK' "$tmp/trace" || fail "a render opened the CAD module or OpenCASCADE"
fi
echo "import's command line as expected"
