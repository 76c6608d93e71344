#!/bin/sh
# Regenerates docs/evaluation.md and docs/images/eval/*.png from scratch (`make evaluation`):
#   1. nsc bench on the four examples, every method across its parameter sweep (256x256, 3 runs);
#   2. seedmap against martin at 512x512 (5 runs), the paper's Table 2 and 3;
#   3. scaling: a grid of 1 to 100,000 patches (256x256), and the teapot at 256^2 to 2048^2, each
#      point its own nsc process per method, so its peak memory is that method's alone;
#   4. the stability table (nsc bench --stability tests/stability --random 4: the cases and four
#      generated random rational ones against the subdivision reference);
#   5. tests/bench/make_report.py: charts and the page from tests/bench/evaluation.md.in.
#
#   evaluate.sh BUILD_DIR [OUT_DIR]      (OUT_DIR: BUILD_DIR/evaluation; wiped first)
#
# NSC_EVAL_RUNS (3), NSC_EVAL_SIZE (256), NSC_EVAL_PAPER_RUNS (5) override the defaults;
# NSC_EVAL_FAST=1 runs a reduced version (smaller sizes, fewer points) to try the pipeline.
set -eu
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=$(cd "$1" && pwd)
NSC=$BUILD/nsc
OUT=${2:-$BUILD/evaluation}
RUNS=${NSC_EVAL_RUNS:-3}
SIZE=${NSC_EVAL_SIZE:-256}
PAPER_RUNS=${NSC_EVAL_PAPER_RUNS:-5}
PAPER_SIZE=512
PATCHES="1 10 100 1000 10000 100000"
SIZES="256 512 1024 2048"
if [ "${NSC_EVAL_FAST:-0}" = 1 ]; then
    RUNS=1 SIZE=64 PAPER_RUNS=1 PAPER_SIZE=128 PATCHES="1 100" SIZES="64 128"
fi
EXAMPLES="$ROOT/examples/teapot.nsc $ROOT/examples/duck.nsc $ROOT/examples/phone.nsc $ROOT/examples/machine_part.nsc"
METHODS="seedmap martin clip mesh"

[ -x "$NSC" ] || { echo "evaluate.sh: no nsc in $BUILD (build it first)" >&2; exit 2; }
rm -rf "$OUT"
mkdir -p "$OUT/patches" "$OUT/size" "$OUT/stability" "$OUT/scenes"
START=$(date +%s)
step() { echo "== $* ($(( $(date +%s) - START )) s, load $(cut -d' ' -f1-3 /proc/loadavg))" >&2; }

step "1. sweeps"
"$NSC" bench $EXAMPLES --runs "$RUNS" --width "$SIZE" --height "$SIZE" -o "$OUT/sweep" >/dev/null

step "2. seedmap against martin (the paper's Table 2)"
"$NSC" bench $EXAMPLES --methods seedmap,martin --defaults-only --runs "$PAPER_RUNS" \
    --width "$PAPER_SIZE" --height "$PAPER_SIZE" -o "$OUT/paper" >/dev/null

step "3a. scaling with the patch count"
for n in $PATCHES; do
    python3 "$ROOT/tests/bench/gen_patch_grid.py" "$OUT/scenes/grid_$n.nsc" "$n"
    for m in $METHODS; do
        "$NSC" bench "$OUT/scenes/grid_$n.nsc" --methods "$m" --defaults-only --no-accuracy \
            --runs 1 --width "$SIZE" --height "$SIZE" -o "$OUT/patches/${n}_$m" >/dev/null 2>&1 ||
            echo "evaluate.sh: $m failed on $n patches" >&2
    done
done

step "3b. scaling with the image size"
for s in $SIZES; do
    for m in $METHODS; do
        "$NSC" bench "$ROOT/examples/teapot.nsc" --methods "$m" --defaults-only --no-accuracy \
            --runs 1 --width "$s" --height "$s" -o "$OUT/size/${s}_$m" >/dev/null 2>&1 ||
            echo "evaluate.sh: $m failed at ${s}x$s" >&2
    done
done

step "4. stability"
"$NSC" bench --stability "$ROOT/tests/stability" --random 4 -o "$OUT/stability" >"$OUT/stability/stdout.txt" 2>&1 ||
    echo "evaluate.sh: the stability suite did not run (see $OUT/stability/stdout.txt)" >&2

step "5. report"
python3 "$ROOT/tests/bench/make_report.py" "$OUT" "$ROOT" "$(( $(date +%s) - START ))"
step "done"
