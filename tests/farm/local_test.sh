#!/usr/bin/env bash
# nsc farm --engine local: the tasks and the merge job run on this machine, giving the files of
# nsc render --frames byte for byte; --resume runs only the task whose part is missing; a failed
# task is named with its log; job scripts record absolute paths.
set -u
nsc=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$tmp"
mkdir inc
cat > inc/colours.inc <<'POV'
#declare Ball = rgb <1, 0.4, 0.2>;
POV
cat > anim.pov <<'POV'
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colours.inc"
camera { location <0, 2, -5> look_at <0, 0.5, 0> }
light_source { <4, 6, -5> color rgb 1 }
sphere { <sin(clock*2*pi), 0.8, cos(clock*2*pi)>, 0.8 pigment { color Ball } finish { phong 0.6 } }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.2 } }
POV
opts=(--frames 1:3 --width 40 --height 30 --spp 2 -I inc)
"$nsc" render anim.pov -o ref.png --aov ref.aov.exr "${opts[@]}" --quiet || fail "render --frames"
"$nsc" farm anim.pov -o out.png --aov out.aov.exr "${opts[@]}" --tiles 3 --chunk 2 --engine local \
    2>farm.err || fail "farm --engine local: $(cat farm.err)"
grep -q "9 frame-tiles in 5 tasks (5 to run)" farm.err || fail "the task count: $(cat farm.err)"
for f in 1 2 3; do
    cmp -s ref$f.png out$f.png || fail "frame $f differs"
    cmp -s ref.aov$f.exr out.aov$f.exr || fail "frame $f's AOVs differ"
done
grep -q "cd '$tmp'" out.farm/task.sh || fail "task.sh does not record the folder"
grep -q "\"$tmp/inc\"" out.farm/job.json || fail "job.json does not record -I absolute"
rm out2.png out.farm/parts/t2_2.exr.json
"$nsc" farm anim.pov -o out.png --aov out.aov.exr "${opts[@]}" --tiles 3 --chunk 2 --engine local \
    --resume 2>farm.err || fail "--resume: $(cat farm.err)"
grep -q "(1 to run)" farm.err || fail "--resume ran more than the missing task: $(cat farm.err)"
cmp -s ref2.png out2.png || fail "frame 2 after --resume differs"
# A task that fails (the scene broken meanwhile) is named with its log, and nothing is merged.
rm out.farm/parts/t1_3.exr.json out3.png
cp anim.pov good.pov; echo "sphere {" >> anim.pov
"$nsc" farm anim.pov -o out.png --aov out.aov.exr "${opts[@]}" --tiles 3 --chunk 2 \
    --engine local --resume 2>farm.err
rc=$?
[[ $rc == 1 ]] && grep -q "task 4: .*task-4.log" farm.err || fail "a failed task: exit $rc: $(cat farm.err)"
grep -q "error" out.farm/logs/task-4.log || fail "the task's log has no error"
[[ ! -e out3.png ]] || fail "a frame was merged from missing parts"
cp good.pov anim.pov
"$nsc" farm anim.pov -o out.png "${opts[@]}" --tiles 2 --engine local --resume 2>farm.err
[[ $? == 2 ]] && grep -q "written for other options" farm.err || fail "--resume with other options: $(cat farm.err)"
echo "1 passed, 0 failed"
