#!/usr/bin/env bash
# Same scene, same image: the float EXR from 1 thread and from 2 threads must be bit-identical,
# for every example scene.
set -u
nsc=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
failures=0; passes=0
for scene in "$root"/examples/*.nsc; do
    name=$(basename "$scene" .nsc)
    "$nsc" render "$scene" -o "$tmp/$name-1.exr" --threads 1 --width 96 --height 72 --spp 2 --quiet || { echo "FAIL: $name with 1 thread"; failures=$((failures+1)); continue; }
    "$nsc" render "$scene" -o "$tmp/$name-2.exr" --threads 2 --width 96 --height 72 --spp 2 --quiet || { echo "FAIL: $name with 2 threads"; failures=$((failures+1)); continue; }
    if cmp -s "$tmp/$name-1.exr" "$tmp/$name-2.exr"; then passes=$((passes+1)); else echo "FAIL: $name differs between 1 and 2 threads"; failures=$((failures+1)); fi
done
# Anti-aliasing traces beyond each tile and jitters by position: the same for 1 and 2 threads,
# through the seed map (the examples' NURBS) too.
for scene in "$root"/examples/teapot.nsc "$root"/examples/duck.nsc; do
    name=$(basename "$scene" .nsc)
    for m in 1 2; do
        "$nsc" render "$scene" -o "$tmp/$name-aa$m-1.exr" --threads 1 --width 96 --height 72 --aa 0.3 --aa-method $m --quiet || { echo "FAIL: $name --aa-method $m with 1 thread"; failures=$((failures+1)); continue; }
        "$nsc" render "$scene" -o "$tmp/$name-aa$m-2.exr" --threads 2 --width 96 --height 72 --aa 0.3 --aa-method $m --quiet || { echo "FAIL: $name --aa-method $m with 2 threads"; failures=$((failures+1)); continue; }
        if cmp -s "$tmp/$name-aa$m-1.exr" "$tmp/$name-aa$m-2.exr"; then passes=$((passes+1)); else echo "FAIL: $name --aa-method $m differs between 1 and 2 threads"; failures=$((failures+1)); fi
    done
done
echo "$passes passed, $failures failed"
[[ $failures -eq 0 && $passes -gt 0 ]]
