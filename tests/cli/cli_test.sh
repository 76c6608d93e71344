#!/usr/bin/env bash
# Behaviour of the nsc command line: help, usage errors, scene errors, I/O errors, outputs.
set -u
nsc=$1; root=$2; stale_exr=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d); trap 'chmod -R u+w "$tmp"; rm -rf "$tmp"' EXIT
failures=0; passes=0
check() {  # check NAME CONDITION...
    local name=$1; shift
    if "$@"; then passes=$((passes + 1)); else echo "FAIL: $name"; failures=$((failures + 1)); fi
}
expect_code() {  # expect_code WANT CMD...
    local want=$1; shift
    "$@" >"$tmp/out" 2>"$tmp/err"; local got=$?
    [[ $got -eq $want ]] || { echo "  exit $got, wanted $want: $*"; sed 's/^/  | /' "$tmp/err" | head -20; return 1; }
}

# --help lists every subcommand; --version prints one.
"$nsc" --help >"$tmp/help"; check "help exits 0" [ $? -eq 0 ]
for cmd in render check dump test probe validate bench; do
    check "help lists $cmd" grep -q "^  $cmd " "$tmp/help"
done
check "version" bash -c "'$nsc' --version | grep -q '^nsc [0-9]'"

# Usage errors: exit 2 with the reason and the usage line.
check "no command" expect_code 2 "$nsc"
check "unknown command" expect_code 2 "$nsc" frobnicate
check "unknown option" expect_code 2 "$nsc" render "$here/simple.nsc" -o "$tmp/a.png" --bogus
check "usage line shown" grep -q "usage: nsc render" "$tmp/err"
check "reason shown" grep -q "unknown option '--bogus'" "$tmp/err"
check "no output" expect_code 2 "$nsc" render "$here/simple.nsc"
check "bad width" expect_code 2 "$nsc" render "$here/simple.nsc" -o "$tmp/a.png" --width 0
check "bad method" expect_code 2 "$nsc" render "$here/simple.nsc" -o "$tmp/a.png" --nurbs-method fast

# A good render writes a PNG, and --stats JSON with the phases.
check "render ok" expect_code 0 "$nsc" render "$here/simple.nsc" -o "$tmp/a.png" \
      --width 64 --height 48 --quiet --stats "$tmp/s.json"
check "png written" bash -c "head -c 8 '$tmp/a.png' | od -An -c | grep -q 'P   N   G'"
for key in '"width": 64' '"height": 48' '"threads"' '"parse"' '"evaluate"' '"build"' '"render"' '"write"' '"camera"'; do
    check "stats has $key" grep -q "$key" "$tmp/s.json"
done
check "no temporaries left" bash -c "! ls -a '$tmp' | grep -q nsc-tmp"
check "auto is a method name" expect_code 0 "$nsc" render "$root/examples/teapot.nsc" -o "$tmp/auto.png" \
      --width 64 --height 48 --quiet --nurbs-method auto --stats "$tmp/auto.json"
check "stats state auto's choice" grep -Eq '"camera_method": "clip \(auto: [0-9]+ k covered pixels' "$tmp/auto.json"
check "check ok" expect_code 0 "$nsc" check "$here/simple.nsc"

# A scene with an error: exit 65, file:line:col, and an existing output left alone.
printf 'sphere { <0,0,0>, 1\n  pigment { color rgb <1,0,0> }\n  bogus_keyword 3\n}\n' >"$tmp/bad.nsc"
cp "$tmp/a.png" "$tmp/keep.png"; cp "$tmp/a.png" "$tmp/keep.orig"
check "scene error exits 65" expect_code 65 "$nsc" render "$tmp/bad.nsc" -o "$tmp/keep.png" --quiet
check "located error" grep -Eq "bad.nsc:[0-9]+:[0-9]+: error:" "$tmp/err"
check "output untouched" cmp -s "$tmp/keep.png" "$tmp/keep.orig"
check "check exits 65" expect_code 65 "$nsc" check "$tmp/bad.nsc"

# I/O errors: exit 74.
check "missing scene" expect_code 74 "$nsc" render "$tmp/nope.nsc" -o "$tmp/b.png"
check "missing folder" expect_code 74 "$nsc" render "$here/simple.nsc" -o "$tmp/no/such/b.png" --quiet
mkdir "$tmp/ro"; chmod a-w "$tmp/ro"
if [[ $(id -u) -ne 0 ]]; then
    check "unwritable folder" expect_code 74 "$nsc" render "$here/simple.nsc" -o "$tmp/ro/b.png" --quiet
else
    echo "note: the unwritable-folder case needs a user that permissions apply to (not root)"
fi
check "output is a folder" expect_code 74 "$nsc" render "$here/simple.nsc" -o "$tmp/ro" --quiet
check "unwritable device" expect_code 74 "$nsc" render "$here/simple.nsc" -o /proc/nsc.png --quiet

# EXR output with AOVs.
check "exr + aov" expect_code 0 "$nsc" render "$here/simple.nsc" -o "$tmp/c.exr" \
      --aov "$tmp/aov.exr" --width 32 --height 24 --quiet
check "exr magic" bash -c "head -c 4 '$tmp/c.exr' | od -An -tx1 | grep -q '76 2f 31 01'"
check "aov needs exr" expect_code 2 "$nsc" render "$here/simple.nsc" -o "$tmp/c.png" --aov "$tmp/aov.png"

# Animation: --frames numbers the files; --frame picks one.
check "frames" expect_code 0 "$nsc" render "$here/simple.nsc" -o "$tmp/anim.png" \
      --frames 1:3 --frame 2 --width 16 --height 12 --quiet
check "frame file named" test -f "$tmp/anim2.png"
check "frame range" expect_code 0 "$nsc" render "$here/simple.nsc" -o "$tmp/range.png" \
      --frames 1:12 --frame 10:11 --width 8 --height 6 --quiet
check "frame range files" test -f "$tmp/range10.png" -a -f "$tmp/range11.png" -a ! -e "$tmp/range12.png"
check "frame range needs --frames" expect_code 2 "$nsc" render "$here/simple.nsc" -o "$tmp/range.png" --frame 2:3

# probe: what one pixel's ray hits; a pixel outside the image is a usage error.
check "probe sky" expect_code 0 "$nsc" probe "$here/simple.nsc" --pixel 0,0 --width 64 --height 48
check "probe sky misses" grep -q "^hit  *no" "$tmp/out"
check "probe sphere" expect_code 0 "$nsc" probe "$here/simple.nsc" --pixel 32,20 --width 64 --height 48
check "probe sphere hits object 1" grep -q "^hit  *object 1" "$tmp/out"
# auto (the default) states its choice: clip for the teapot at 512x512, the seed map at 1920x1080.
check "probe auto small" expect_code 0 "$nsc" probe "$root/examples/teapot.nsc" --pixel 256,256 --width 512 --height 512
check "probe auto chose clip" grep -Eq "^camera method  clip \(auto: [0-9]+ k covered pixels x 1 samples: seedmap [0-9.]+ s, clip [0-9.]+ s\)" "$tmp/out"
check "probe auto clip answered" grep -Eq "^method  *clip" "$tmp/out"
check "probe auto large" expect_code 0 "$nsc" probe "$root/examples/teapot.nsc" --pixel 960,540 --width 1920 --height 1080
check "probe auto chose seedmap" grep -Eq "^camera method  seedmap \(auto: " "$tmp/out"
check "probe teapot" expect_code 0 "$nsc" probe "$root/examples/teapot.nsc" --pixel 256,256 --width 512 --height 512 --nurbs-method seedmap
check "probe teapot by seedmap" grep -Eq "^method  *seedmap" "$tmp/out"
check "probe states explicit method" grep -Eq "^camera method  seedmap$" "$tmp/out"
check "probe teapot uv" grep -Eq "^u v  *[0-9.e-]+ [0-9.e-]+" "$tmp/out"
# The Newton trace: the pixel's own seed, numbered Newton steps, how the start ended; --json
# carries the same events, and its iterations equal the hit's.
check "probe trace seed" grep -Eq "^  seed  +pixel 256,256 \(own\): object 1" "$tmp/out"
check "probe trace iteration" grep -Eq "^  iteration 1 +u v .* det .* step " "$tmp/out"
check "probe trace converged" grep -Eq "^  converged +u v .* t [0-9.e-]+" "$tmp/out"
check "probe json" expect_code 0 "$nsc" probe "$root/examples/teapot.nsc" --pixel 256,256 --width 512 --height 512 --json --nurbs-method seedmap
check "probe json trace" python3 -c '
import json, sys
p = json.load(open(sys.argv[1]))
ev = p["trace"]
assert p["hit"] and p["method"] == "seedmap" and p["camera_method"] == "seedmap", p
assert ev[0]["event"] == "seed" and ev[0]["pixel"] == [256, 256] and not ev[0]["neighbour"]
ends = [e for e in ev if e["event"] == "end" and e["end"] == "converged"]
assert ends and ends[-1]["uv"] == p["uv"] and ends[-1]["t"] == p["Z"], ends
start = [e for e in ev if e["event"] == "start"][-1]
assert ends[-1]["residual"] <= start["tolerance"]
assert sum(e["event"] == "iteration" for e in ev) == p["iterations"] == p["counters"]["seedmap.iterations"]
' "$tmp/out"
check "probe clip trace" expect_code 0 "$nsc" probe "$root/examples/teapot.nsc" --pixel 256,256 --width 512 --height 512 --nurbs-method clip
check "probe clip steps and roots" grep -Eq "^  clip  +object 1: [1-9][0-9]* clipping/subdivision steps, [1-9][0-9]* roots" "$tmp/out"
check "probe martin trace" expect_code 0 "$nsc" probe "$root/examples/teapot.nsc" --pixel 256,256 --width 512 --height 512 --nurbs-method martin
check "probe martin leaves" grep -Eq "^  start  +object [0-9]+ piece [0-9]+ at u v" "$tmp/out"
check "probe outside" expect_code 2 "$nsc" probe "$here/simple.nsc" --pixel 64,0 --width 64 --height 48
check "probe no pixel" expect_code 2 "$nsc" probe "$here/simple.nsc"

# validate: the teapot's 32 Bezier patches against OpenSubdiv.
check "validate teapot" expect_code 0 "$nsc" validate "$root/examples/teapot.nsc" --width 64 --height 48
check "validate eligible" grep -q "32 eligible surfaces (0 over their bound)" "$tmp/out"
check "validate no nurbs" expect_code 0 "$nsc" validate "$here/simple.nsc" --width 32 --height 24

# The OpenEXR and OpenSubdiv modules pass C++ types: one that is not of this build (here, the
# other module in its place) is refused with a message, and nothing is written.
modules=$(dirname "$nsc")
check "exr through the module" expect_code 0 "$nsc" render "$here/simple.nsc" -o "$tmp/m.exr" \
      --width 16 --height 12 --quiet
for module in "$stale_exr" "$modules/nsc_osd.so"; do  # the right entry with another stamp; none
    check "exr module $(basename "$module") refused" expect_code 74 env NSC_EXR_MODULE="$module" \
          "$nsc" render "$here/simple.nsc" -o "$tmp/m2.exr" --width 16 --height 12 --quiet
    check "exr refusal says why" grep -q "nsc_exr.so is not from this nsc build" "$tmp/err"
    check "exr refusal writes nothing" test ! -e "$tmp/m2.exr"
done
check "osd module of another build refused" expect_code 70 env NSC_OSD_MODULE="$modules/nsc_exr.so" \
      "$nsc" validate "$root/examples/teapot.nsc" --width 16 --height 12
check "osd refusal says why" grep -q "nsc_osd.so is not from this nsc build" "$tmp/err"

# POV-Ray's own teapot scene (Debian povray-examples, installed by make test) reads unchanged.
teapot_pov=/usr/share/doc/povray/examples/advanced/teapot/teapot.pov
check "povray teapot.pov present" test -f "$teapot_pov"
check "povray teapot.pov evaluates" expect_code 0 "$nsc" check -I /usr/share/povray-3.7/include "$teapot_pov"
check "povray teapot.pov renders" expect_code 0 "$nsc" render -I /usr/share/povray-3.7/include \
      "$teapot_pov" -o "$tmp/pov_teapot.png" --width 64 --height 48 --quiet

# #fopen ... write: a scene writes beside itself, again on a later run (nsc created the file),
# never over a file nsc did not create, and outside its folders only with --allow-write.
mkdir -p "$tmp/io/scene" "$tmp/io/other"
printf '#fopen F "data.txt" write\n#write (F, 42, "\\n")\n#fclose F\n' >"$tmp/io/scene/w.nsc"
check "scene writes its data file" expect_code 0 "$nsc" check "$tmp/io/scene/w.nsc"
check "data written" grep -qx 42 "$tmp/io/scene/data.txt"
check "written again on a later run" expect_code 0 "$nsc" check "$tmp/io/scene/w.nsc"
echo mine >"$tmp/io/scene/mine.txt"
printf '#fopen F "mine.txt" write\n' >"$tmp/io/scene/clobber.nsc"
check "a user's file is not clobbered" expect_code 65 "$nsc" check "$tmp/io/scene/clobber.nsc"
check "the user's file is intact" grep -qx mine "$tmp/io/scene/mine.txt"
printf '#fopen F "%s/io/other/out.txt" write\n#fclose F\n' "$tmp" >"$tmp/io/scene/outside.nsc"
check "outside needs --allow-write" expect_code 65 "$nsc" check "$tmp/io/scene/outside.nsc"
check "allowed with --allow-write" expect_code 0 "$nsc" check "$tmp/io/scene/outside.nsc" \
      --allow-write "$tmp/io/other"
check "render may write beside its output" expect_code 0 "$nsc" render \
      "$tmp/io/scene/outside.nsc" -o "$tmp/io/other/image.png" --width 8 --height 8 --quiet

# POV-Ray's command line: switches, INI files, notes for what nsc ignores (docs/cli.md).
mkdir -p "$tmp/pov/scenes" "$tmp/pov/out"
cp "$here/simple.nsc" "$tmp/pov/scenes/simple.nsc"
png_size() {  # png_size FILE: "WIDTHxHEIGHT" from the IHDR chunk
    python3 -c 'import struct, sys; d = open(sys.argv[1], "rb").read(24); print("%dx%d" % struct.unpack(">II", d[16:24]))' "$1"
}
check "povray switches" expect_code 0 "$nsc" "+I$here/simple.nsc" "+O$tmp/pov/sw.png" +W32 +H24 -D
check "povray switches: the image" test "$(png_size "$tmp/pov/sw.png")" = 32x24
check "povray -D is no define" bash -c "! grep -q 'define' '$tmp/err'"
check "povray output gets .png" bash -c "cd '$tmp/pov/out' && '$nsc' +I../scenes/simple.nsc +Oplain +W8 +H8 +A +R2 2>/dev/null && test -f plain.png"
check "povray output beside the scene" expect_code 0 "$nsc" "+I$tmp/pov/scenes/simple.nsc" +W8 +H8 +FE
check "povray default output" test -f "$tmp/pov/scenes/simple.exr"
check "povray ignored key" expect_code 0 "$nsc" "+I$here/simple.nsc" "+O$tmp/pov/p.png" +W8 +H8 +P +A0.3
check "povray ignored key: one note" grep -q "^nsc: note: INI key 'Pause_When_Done' (+P, command line) is ignored: " "$tmp/err"
check "povray threshold used: no note" bash -c "! grep -q 'Antialias_Threshold' '$tmp/err'"
check "povray unknown switch" expect_code 2 "$nsc" "+I$here/simple.nsc" "+O$tmp/pov/u.png" +Zap
check "povray unknown switch named" grep -q "unknown POV-Ray switch '+Zap'" "$tmp/err"
check "povray usage shown" grep -q "^usage: nsc +ISCENE" "$tmp/err"
check "povray unknown key" expect_code 2 "$nsc" "+I$here/simple.nsc" Frobnicate=1
check "povray unknown key named" grep -q "unknown INI key 'Frobnicate'" "$tmp/err"
check "povray missing ini" expect_code 74 "$nsc" "$tmp/pov/none.ini"
# An INI file with frames: relative Input_File_Name against the INI's folder, Output_File_Name
# against the current one, frame numbers padded to the final frame's digits, a subset, a section.
cat >"$tmp/pov/scenes/anim.ini" <<'EOF'
; three frames of the CLI scene
Input_File_Name=simple.nsc
Output_File_Name=frame
+w16 +h12
Initial_Frame=1
Final_Frame=3
Antialias=Off
Pause_When_Done=On   ; nsc does not pause: a note
[Long]
Final_Frame=10
Subset_Start_Frame=9
EOF
check "ini with frames" bash -c "cd '$tmp/pov/out' && '$nsc' ../scenes/anim.ini 2>'$tmp/err'"
check "ini frames written" test -f "$tmp/pov/out/frame1.png" -a -f "$tmp/pov/out/frame3.png" -a ! -e "$tmp/pov/out/frame4.png"
check "ini frame size" test "$(png_size "$tmp/pov/out/frame2.png")" = 16x12
check "ini note names file:line" grep -q "INI key 'Pause_When_Done' (../scenes/anim.ini:8) is ignored" "$tmp/err"
check "ini section and subset" bash -c "cd '$tmp/pov/out' && '$nsc' '../scenes/anim.ini[long]' 2>/dev/null"
check "ini subset numbered as the shot" test -f "$tmp/pov/out/frame09.png" -a -f "$tmp/pov/out/frame10.png" -a ! -e "$tmp/pov/out/frame08.png"
printf 'Width=8\nHeight=6\nTest_Abort=on\n' >"$tmp/pov/size.ini"
check "render takes an ini" expect_code 0 "$nsc" render "$here/simple.nsc" "$tmp/pov/size.ini" -o "$tmp/pov/r.png" --quiet
check "render's ini size" test "$(png_size "$tmp/pov/r.png")" = 8x6
check "render's ini note" grep -q "INI key 'Test_Abort' ($tmp/pov/size.ini:3) is ignored" "$tmp/err"
check "render's options win" expect_code 0 "$nsc" render "$here/simple.nsc" "$tmp/pov/size.ini" +W4 -W 10 -o "$tmp/pov/r2.png" --quiet
check "render's -W over +W" test "$(png_size "$tmp/pov/r2.png")" = 10x6
check "check takes an ini" expect_code 0 "$nsc" check "$tmp/pov/scenes/anim.ini"
check "check notes the output" grep -q "nsc check does not take --output" "$tmp/err"
check "check unknown switch" expect_code 2 "$nsc" check "$here/simple.nsc" +Zap
check "check usage shown" grep -q "usage: nsc check" "$tmp/err"

# Progress goes nowhere when stderr is not a terminal.
"$nsc" render "$here/simple.nsc" -o "$tmp/d.png" --width 32 --height 24 2>"$tmp/err"
check "no progress when not a tty" bash -c "! grep -q '%' '$tmp/err'"

echo "$passes passed, $failures failed"
[[ $failures -eq 0 ]]
