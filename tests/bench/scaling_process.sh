#!/bin/sh
# Whole-process CPU (user + sys) and peak RSS of `nsc render --threads 1` on the patch grids of
# the scaling chart (gen_patch_grid.py), seedmap against clip, optionally against a second nsc
# (an earlier build) in the same run, configurations interleaved round by round:
#
#   scaling_process.sh NSC [NSC_BEFORE] [ROUNDS]     (NSC_SCALING_PATCHES, NSC_SCALING_SIZES)
#
# Prints one line per process: round patches size binary method user_s sys_s peak_rss_kb, then
# the medians and the ratios seedmap / clip per point.
set -eu
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
NSC=$1
BEFORE=${2:-}
ROUNDS=${3:-3}
PATCHES=${NSC_SCALING_PATCHES:-"1000 10000 100000"}
SIZES=${NSC_SCALING_SIZES:-"512x512 1920x1080"}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
for n in $PATCHES; do python3 "$ROOT/tests/bench/gen_patch_grid.py" "$WORK/grid_$n.nsc" "$n"; done
CONFIGS="after:seedmap after:clip"
[ -n "$BEFORE" ] && CONFIGS="before:seedmap $CONFIGS"
r=1
while [ "$r" -le "$ROUNDS" ]; do
    for n in $PATCHES; do
        for wh in $SIZES; do
            for cfg in $CONFIGS; do
                bin=${cfg%:*} m=${cfg#*:}
                [ "$bin" = before ] && B=$BEFORE || B=$NSC
                /usr/bin/time -f "$r $n $wh $bin $m %U %S %M" -o "$WORK/t" "$B" render \
                    "$WORK/grid_$n.nsc" -o "$WORK/out.png" --width "${wh%x*}" --height "${wh#*x}" \
                    --threads 1 --quiet --nurbs-method "$m" >/dev/null 2>&1
                cat "$WORK/t" | tee -a "$WORK/all"
            done
        done
    done
    r=$((r + 1))
done
python3 - "$WORK/all" <<'PY'
import statistics, sys
rows = {}
for line in open(sys.argv[1]):
    r, n, wh, b, m, u, s, k = line.split()
    rows.setdefault((int(n), wh, b, m), []).append((float(u) + float(s), int(k) / 1024))
print("patches size | CPU s: seedmap(before) seedmap clip | seedmap/clip (before) | peak MB: seedmap(before) seedmap clip")
for n, wh in sorted({(k[0], k[1]) for k in rows}):
    med = lambda b, m, i: statistics.median(x[i] for x in rows[(n, wh, b, m)]) if (n, wh, b, m) in rows else float("nan")
    cb, ca, cc = med("before", "seedmap", 0), med("after", "seedmap", 0), med("after", "clip", 0)
    print("%d %s | %.2f %.2f %.2f | %.2f (%.2f) | %.0f %.0f %.0f" % (
        n, wh, cb, ca, cc, ca / cc, cb / cc, med("before", "seedmap", 1), med("after", "seedmap", 1),
        med("after", "clip", 1)))
PY
