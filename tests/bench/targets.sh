#!/usr/bin/env bash
# targets.sh BUILD_DIR [OUT.md]
#
# Reruns every speed target of issue 6 with one command and writes the figures, the machine and
# the exact command lines into OUT.md (default docs/performance.md, between its
# `<!-- targets:begin -->` and `<!-- targets:end -->` marker lines; a file without them gets only
# the generated part). The targets:
#   (a) seedmap against martin on the camera rays of the four example scenes at 512x512
#       (nsc_methods_bench --scene, CPU seconds of the ray loop, same run): ratio <= 0.5;
#   (b) the teapot at 512x512, one sample, one point light with shadows, a floor plane: nsc's
#       whole-process CPU (user+sys, /usr/bin/time) against POV-Ray 3.7's on the same file
#       (POV-Ray's own teapot.inc, bicubic_patch type 1, u_steps 5), with peak memory: <= 0.5;
#   (c) camera-ray throughput on NURBS hits, per core (seedmap, one thread): >= 3 M hits/s;
#   (d) thread scaling on examples/teapot.nsc, whole process and build + trace phase: 2 threads
#       >= 1.8x one thread;
#   (e) issue 22's whole-process rows: teapot_minimal at 512x512 and 1920x1080 (E_SIZES), one
#       thread, each camera method (seedmap, martin, clip, auto = the default) and POV-Ray, CPU
#       and peak RSS; ratios seedmap/martin, seedmap/clip, auto/POV-Ray in each run.
# Every figure is the median and the minimum (best) of RUNS runs (default 5), the configurations
# interleaved run by run so that a change in machine load hits all of them alike.
# Environment: RUNS=N, SIZE=N (default 512), E_SIZES="512x512 1920x1080", KEEP=1 keeps the work
# folder.
# Needs: BUILD_DIR/nsc and BUILD_DIR/tests/bench/nsc_methods_bench (Release build), povray 3.7,
# POV-Ray's teapot example (Debian povray-examples: cmake/install-deps.sh --test), /usr/bin/time,
# python3 (standard library only).
set -euo pipefail

usage() { echo "usage: targets.sh BUILD_DIR [OUT.md]" >&2; exit 2; }
die() { echo "targets.sh: $*" >&2; exit 1; }
[ $# -ge 1 ] && [ $# -le 2 ] || usage
BUILD=$(cd "$1" 2>/dev/null && pwd) || die "no build folder '$1'"
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
OUT=${2:-$ROOT/docs/performance.md}
RUNS=${RUNS:-5}
SIZE=${SIZE:-512}
E_SIZES=${E_SIZES:-512x512 1920x1080}
[[ $RUNS =~ ^[1-9][0-9]*$ ]] || die "RUNS must be a positive integer (got '$RUNS')"
[[ $SIZE =~ ^[1-9][0-9]*$ ]] || die "SIZE must be a positive integer (got '$SIZE')"

NSC=$BUILD/nsc
MB=$BUILD/tests/bench/nsc_methods_bench
POV_TEAPOT_DIR=/usr/share/doc/povray/examples/advanced/teapot
POV_INCLUDE=/usr/share/povray-3.7/include
[ -x "$NSC" ] || die "no nsc executable in $BUILD (cmake --build $BUILD --target nsc)"
[ -x "$MB" ] || die "no $MB (cmake --build $BUILD --target nsc_methods_bench)"
command -v povray >/dev/null || die "povray not found (cmake/install-deps.sh --test installs POV-Ray 3.7)"
povray --version 2>&1 | grep -q 'POV-Ray 3\.7' || die "povray is not POV-Ray 3.7: $(povray --version 2>&1 | head -1)"
[ -f "$POV_TEAPOT_DIR/teapot.inc" ] && [ -f "$POV_TEAPOT_DIR/teapot.pov" ] ||
    die "POV-Ray's teapot example is missing in $POV_TEAPOT_DIR (Debian povray-examples; cmake/install-deps.sh --test)"
[ -d "$POV_INCLUDE" ] || die "POV-Ray's include folder $POV_INCLUDE is missing (Debian povray-includes)"
[ -x /usr/bin/time ] || die "/usr/bin/time not found (Debian package time)"
command -v python3 >/dev/null || die "python3 not found"
build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$BUILD/CMakeCache.txt" 2>/dev/null || true)
[ "$build_type" = Release ] || echo "targets.sh: warning: $BUILD is a '${build_type:-unknown}' build; the targets are for Release" >&2
grep -q '^NSC_SANITIZE:BOOL=ON' "$BUILD/CMakeCache.txt" 2>/dev/null &&
    echo "targets.sh: warning: $BUILD is a sanitizer build: figures are meaningless" >&2

WORK=$(mktemp -d /tmp/nsc-targets.XXXXXX)  # under /tmp: POV-Ray's default I/O security allows it
cleanup() { [ "${KEEP:-0}" = 1 ] && echo "targets.sh: work folder kept: $WORK" >&2 || rm -rf "$WORK"; }
trap cleanup EXIT
RES=$WORK/results.tsv   # figure<TAB>run<TAB>key=value ...
CMDS=$WORK/commands.txt # figure<TAB>command line, one per configuration
: >"$RES"; : >"$CMDS"

# The minimal scene issue 6 states: POV-Ray's teapot.inc, one point light with shadows, a floor
# plane, one sample (no anti-aliasing), nothing else. POV-Ray and nsc read this same file.
cat >"$WORK/teapot_minimal.pov" <<'EOF'
// issue 6's teapot target: POV-Ray's own teapot.inc (32 bicubic_patch type 1, u_steps 5),
// one point light with shadows, a floor plane, one sample per pixel.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Teapot_Texture = texture { pigment { color rgb <0.7, 0.12, 0.06> } finish { phong 0.6 } };
#declare Teapot_Orientation = <-90, 0, 0>;  // teapot.inc is z-up; stand it on y = 0
#include "teapot.inc"
camera { location <0, 5, -9> look_at <0, 1.2, 0> right x*image_width/image_height angle 45 }
light_source { <-6, 12, -8> color rgb 1 }
plane { y, 0 pigment { color rgb 0.7 } }
EOF
cp "$POV_TEAPOT_DIR/teapot.pov" "$WORK/teapot_povray.pov"  # POV-Ray's own scene (chrome, two planes)

record_cmd() {  # figure, command line (printed once per configuration)
    grep -qF "$1	$2" "$CMDS" || printf '%s\t%s\n' "$1" "$2" >>"$CMDS"
}

# One whole-process measurement: user+sys CPU, wall and peak RSS from /usr/bin/time.
timed() {  # key run logfile cmd...
    local key=$1 run=$2 log=$3
    shift 3
    if ! /usr/bin/time -f "%U %S %e %M" -o "$WORK/time.txt" "$@" >"$log" 2>&1; then
        echo "targets.sh: command failed (log $log):" >&2
        echo "  $*" >&2
        tail -5 "$log" >&2 || true
        KEEP=1
        exit 1
    fi
    read -r u s e m <"$WORK/time.txt"
    printf '%s\t%s\tcpu=%s wall=%s rss_kb=%s\n' "$key" "$run" "$(python3 -c "print($u+$s)")" "$e" "$m" >>"$RES"
}

# Appends nsc's --stats phases (seconds) to the last result line.
append_stats() {  # stats.json
    local kv
    kv=$(python3 - "$1" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
s, t = j["seconds"], j.get("timings", {})
out = {k: s.get(k, 0) for k in ("parse", "evaluate", "build", "render", "write", "total")}
for k in ("gl_load", "gl_context", "raster", "tessellate"):
    out[k] = t.get("seedmap." + k, 0)
# Build and trace: all but loading the scene and writing the image. seconds.render alone is no
# measure of scaling: with two threads it holds the seed map's build (run beside the tracing),
# with one it does not.
out["trace"] = out["total"] - out["parse"] - out["evaluate"] - out["write"]
print(" ".join(f"{k}={v}" for k, v in out.items()))
EOF
)
    sed -i "\$s/\$/ $kv/" "$RES"
}

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
date_start=$(date -u '+%Y-%m-%d %H:%M UTC')
t_start=$(date +%s)
echo "targets.sh: $RUNS runs per figure, ${SIZE}x${SIZE}; load average $load_before; work folder $WORK" >&2

SCENES=(teapot duck phone machine_part)
for run in $(seq 1 "$RUNS"); do
    echo "targets.sh: run $run of $RUNS" >&2
    # (a) + (c): camera rays only, seedmap and martin back to back in one process per scene.
    for s in "${SCENES[@]}"; do
        cmd=("$MB" --scene "$ROOT/examples/$s.nsc" -I "$ROOT/stdlib" --size "$SIZE" --methods seedmap,martin
             --threads 1 --repeat 2)
        record_cmd a "${cmd[*]}"
        "${cmd[@]}" >"$WORK/mb.$s.$run.txt" 2>&1 || { KEEP=1; die "nsc_methods_bench failed on $s (see $WORK/mb.$s.$run.txt)"; }
        grep '^RESULT ' "$WORK/mb.$s.$run.txt" | sed "s/^RESULT /a	$run	/" >>"$RES"
        grep -q 'warning' "$WORK/mb.$s.$run.txt" && { grep warning "$WORK/mb.$s.$run.txt" | sed 's/^ */targets.sh: /' >&2; }
    done
    # (b): nsc and POV-Ray on the same two files, 1 and 2 threads.
    for scene in teapot_minimal teapot_povray; do
        for t in 1 2; do
            cmd=("$NSC" render "$WORK/$scene.pov" -o "$WORK/$scene.nsc.t$t.png" --width "$SIZE" --height "$SIZE"
                 --threads "$t" --quiet --stats "$WORK/$scene.t$t.json" -I "$POV_TEAPOT_DIR" -I "$POV_INCLUDE")
            record_cmd b "${cmd[*]}"
            timed "b scene=$scene tool=nsc threads=$t" "$run" "$WORK/log.nsc" "${cmd[@]}"
            append_stats "$WORK/$scene.t$t.json"
            cmd=(povray -D "+W$SIZE" "+H$SIZE" -A "+WT$t" "+O$scene.pov.t$t.png" "+L$POV_TEAPOT_DIR"
                 "+L$POV_INCLUDE" "$scene.pov")
            record_cmd b "(cd WORK && ${cmd[*]})"
            (cd "$WORK" && timed "b scene=$scene tool=povray threads=$t" "$run" "$WORK/log.pov" "${cmd[@]}")
        done
    done
    # (d): nsc's own teapot scene, whole process and build + trace phase, 1 and 2 threads.
    for t in 1 2; do
        cmd=("$NSC" render "$ROOT/examples/teapot.nsc" -o "$WORK/teapot.t$t.png" --width "$SIZE" --height "$SIZE"
             --threads "$t" --quiet --stats "$WORK/teapot.t$t.json" -I "$ROOT/stdlib")
        record_cmd d "${cmd[*]}"
        timed "d threads=$t" "$run" "$WORK/log.d" "${cmd[@]}"
        append_stats "$WORK/teapot.t$t.json"
    done
    # (e): each camera method as a whole process, one thread, against each other and POV-Ray.
    for wh in $E_SIZES; do
        ew=${wh%x*} eh=${wh#*x}
        for meth in seedmap martin clip auto; do  # not m, u, s or e: timed() reads those
            cmd=("$NSC" render "$WORK/teapot_minimal.pov" -o "$WORK/e.$meth.$wh.png" --width "$ew" --height "$eh"
                 --threads 1 --quiet --nurbs-method "$meth" --stats "$WORK/e.$meth.json" -I "$POV_TEAPOT_DIR" -I "$POV_INCLUDE")
            record_cmd e "${cmd[*]}"
            timed "e size=$wh tool=$meth" "$run" "$WORK/log.e" "${cmd[@]}"
            append_stats "$WORK/e.$meth.json"
        done
        cmd=(povray -D "+W$ew" "+H$eh" -A +WT1 "+Oe.pov.$wh.png" "+L$POV_TEAPOT_DIR" "+L$POV_INCLUDE" teapot_minimal.pov)
        record_cmd e "(cd WORK && ${cmd[*]})"
        (cd "$WORK" && timed "e size=$wh tool=povray" "$run" "$WORK/log.pov" "${cmd[@]}")
    done
done
# The kernels' micro-benchmarks (issue 7), once, when the build has them (Google Benchmark).
MICRO=$BUILD/tests/bench/nsc_micro_bench
if [ -x "$MICRO" ]; then
    echo "targets.sh: micro-benchmarks" >&2
    micro_cmd=("$MICRO" --benchmark_min_time=0.2 --benchmark_color=false)
    printf '%s\n' "${micro_cmd[*]}" >"$WORK/micro.cmd"
    "${micro_cmd[@]}" >"$WORK/micro.txt" 2>"$WORK/micro.err" || { KEEP=1; die "nsc_micro_bench failed (see $WORK/micro.err)"; }
else
    echo "targets.sh: no $MICRO (Google Benchmark missing at configure time): micro-benchmarks skipped" >&2
fi

load_after=$(cut -d' ' -f1-3 /proc/loadavg)
elapsed=$(( $(date +%s) - t_start ))

cpu_model=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
export WORK RES CMDS RUNS SIZE OUT ROOT BUILD build_type load_before load_after date_start elapsed cpu_model
export nproc_n=$(nproc) kernel=$(uname -sr) nsc_version=$("$NSC" --version 2>&1 | head -1)
export povray_version=$(povray --version 2>&1 | grep -m1 '^POV-Ray' || echo unknown) git_rev=$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)
export git_dirty=$(git -C "$ROOT" status --porcelain --untracked-files=no 2>/dev/null | grep -q . && echo ", with local changes" || true)
python3 - >"$WORK/report.md" <<'EOF'
# Turns results.tsv into the Markdown of the generated part: machine, tables, commands.
import os, statistics
E = os.environ
RUNS = int(E["RUNS"])
rows = []  # (figure, run, {key: value})
for line in open(E["RES"]):
    fig, run, kv = line.rstrip("\n").split("\t")
    fields = fig.split()
    d = dict(x.split("=", 1) for x in fields[1:] + kv.split())
    rows.append((fields[0], int(run), d))

def sel(fig, **want):
    return [(r, d) for f, r, d in rows if f == fig and all(d.get(k) == str(v) for k, v in want.items())]

def vals(fig, key, **want):
    return [float(d[key]) for _, d in sel(fig, **want)]

def med(xs): return statistics.median(xs) if xs else float("nan")
def mm(xs, fmt="{:.3f}"):  # "median / min"
    return (fmt + " / " + fmt).format(med(xs), min(xs)) if xs else "n/a"
def mark(ok): return "met" if ok else "**missed**"

print(f"## Figures of the last run\n")
print(f"Generated by `tests/bench/targets.sh` on {E['date_start']} in {E['elapsed']} s, {RUNS} runs "
      f"per figure, {E['SIZE']}×{E['SIZE']}. Every cell is **median / min** over the runs unless it "
      f"says otherwise (for rates: from the median and the minimum time).\n")
print("| machine | |\n|---|---|")
print(f"| CPU | {E['cpu_model']} |")
print(f"| cores (`nproc`) | {E['nproc_n']} |")
print(f"| load average (1, 5, 15 min) before → after | {E['load_before']} → {E['load_after']} |")
print(f"| kernel | {E['kernel']} |")
print(f"| build | `{E['BUILD']}`, CMAKE_BUILD_TYPE={E['build_type'] or 'unknown'} |")
print(f"| nsc | {E['nsc_version']}, git {E['git_rev']}{E['git_dirty']} |")
print(f"| POV-Ray | {E['povray_version']} |\n")

# (a) seedmap / martin
paper = {"duck": "0.867", "phone": "0.793", "machine_part": "0.858"}
print("### (a) seedmap against martin, camera rays (target ≤ 0.5; paper 0.79–0.87)\n")
print("One process per scene and run traces the image's camera rays (one per pixel centre, the "
      "image twice per timing) with seedmap, then martin, on one thread; CPU seconds of the ray "
      "loops. *With build* adds each method's preprocessing (wall seconds: Bézier pieces, "
      "tessellation and the OpenGL seed map for seedmap; refinement and BVH for martin) but "
      "not the seed map's one-time OpenGL start-up per process (library load and context, its "
      "own column). Ratios are taken per run, between figures of the same process.\n")
print("| scene | patches | seedmap CPU s | martin CPU s | seedmap build s | martin build s | GL start-up s | seedmap/martin, rays | with build | paper | target ≤ 0.5 |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
scenes = []
for f, _, d in rows:
    if f == "a" and d["scene"] not in scenes: scenes.append(d["scene"])
worst = 0
for s in scenes:
    ratios, ratios_b = [], []
    for r in range(1, RUNS + 1):
        sm = sel("a", scene=s, method="seedmap", threads=1)
        ma = sel("a", scene=s, method="martin", threads=1)
        sm = [d for rr, d in sm if rr == r]; ma = [d for rr, d in ma if rr == r]
        if sm and ma:
            ratios.append(float(sm[0]["cpu_s"]) / float(ma[0]["cpu_s"]))
            b_sm = float(sm[0]["build_s"]) - float(sm[0]["gl_once_s"])
            ratios_b.append((float(sm[0]["cpu_s"]) + b_sm) / (float(ma[0]["cpu_s"]) + float(ma[0]["build_s"])))
    patches = sel("a", scene=s)[0][1]["patches"]
    worst = max(worst, med(ratios))
    print(f"| {s} | {patches} | {mm(vals('a', 'cpu_s', scene=s, method='seedmap'))} | "
          f"{mm(vals('a', 'cpu_s', scene=s, method='martin'))} | "
          f"{mm([b - g for b, g in zip(vals('a', 'build_s', scene=s, method='seedmap'), vals('a', 'gl_once_s', scene=s, method='seedmap'))])} | "
          f"{mm(vals('a', 'build_s', scene=s, method='martin'), '{:.4f}')} | "
          f"{mm(vals('a', 'gl_once_s', scene=s, method='seedmap'))} | {mm(ratios)} | {mm(ratios_b)} | "
          f"{paper.get(s, '—')} | {mark(med(ratios) <= 0.5)} |")
print()

# (c) throughput
print("### (c) camera-ray throughput on NURBS hits, per core (target ≥ 3 M hits/s)\n")
print("From the seedmap runs of (a): NURBS hits divided by the ray loop's CPU seconds on one "
      "thread (misses cost time but do not count).\n")
print("| scene | rays | NURBS hits | M hits/s per core (median time / best time) | target ≥ 3 |")
print("|---|---|---|---|---|")
for s in scenes:
    sm = [d for _, d in sel("a", scene=s, method="seedmap", threads=1)]
    if not sm: continue
    hits, rays = float(sm[0]["hits"]), float(sm[0]["rays"])
    cpu = [float(d["cpu_s"]) for d in sm]
    rate_med, rate_best = hits / med(cpu) / 1e6, hits / min(cpu) / 1e6
    print(f"| {s} | {int(rays)} | {int(hits)} | {rate_med:.2f} / {rate_best:.2f} | {mark(rate_med >= 3)} |")
print()

# (b) against POV-Ray
print("### (b) the teapot against POV-Ray 3.7, whole process (target nsc CPU ≤ 0.5 × POV-Ray's)\n")
print("Both programs read the same file, at one sample per pixel. `teapot_minimal` is the scene "
      "issue 6 states: POV-Ray's `teapot.inc` (32 `bicubic_patch type 1 … u_steps 5 v_steps 5`), one "
      "point light with shadows, a floor plane, nothing else (its text is below). `teapot_povray` is "
      "POV-Ray's own `teapot.pov` (chrome teapot: reflection rays; a floor and a back wall). CPU is "
      "user+sys of the whole process (`/usr/bin/time`), peak memory its maximum resident set. The "
      "ratio is nsc/POV-Ray: of the medians, and of the best runs (best of N).\n")
print("| scene | threads | nsc CPU s | POV-Ray CPU s | nsc wall s | POV-Ray wall s | nsc peak MB | POV-Ray peak MB | ratio, medians | ratio, best of N | target ≤ 0.5 |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for scene in ("teapot_minimal", "teapot_povray"):
    for t in (1, 2):
        n = vals("b", "cpu", scene=scene, tool="nsc", threads=t)
        p = vals("b", "cpu", scene=scene, tool="povray", threads=t)
        nw = vals("b", "wall", scene=scene, tool="nsc", threads=t)
        pw = vals("b", "wall", scene=scene, tool="povray", threads=t)
        nm = [x / 1024 for x in vals("b", "rss_kb", scene=scene, tool="nsc", threads=t)]
        pm = [x / 1024 for x in vals("b", "rss_kb", scene=scene, tool="povray", threads=t)]
        rm, rb = med(n) / med(p), min(n) / min(p)
        print(f"| {scene} | {t} | {mm(n)} | {mm(p)} | {mm(nw)} | {mm(pw)} | {med(nm):.0f} | "
              f"{med(pm):.0f} | {rm:.3f} | {rb:.3f} | {mark(rm <= 0.5)} |")
print("\nPeak memory: median over the runs.\n")
print("Where nsc's time goes in these runs (`--stats` phases, wall seconds, median / min; the "
      "seed map's OpenGL start-up and rasterisation are part of *build*):\n")
print("| scene | threads | parse+evaluate | build | of it: GL load | GL context | raster | tessellate | render | write | total |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for scene in ("teapot_minimal", "teapot_povray"):
    for t in (1, 2):
        w = dict(scene=scene, tool="nsc", threads=t)
        pe = [a + b for a, b in zip(vals("b", "parse", **w), vals("b", "evaluate", **w))]
        cells = [mm(pe)] + [mm(vals("b", k, **w)) for k in
                            ("build", "gl_load", "gl_context", "raster", "tessellate", "render", "write", "total")]
        print(f"| {scene} | {t} | " + " | ".join(cells) + " |")
print()

# (d) threads
print("### (d) thread scaling on examples/teapot.nsc (target 2 threads ≥ 1.8 × one thread)\n")
print("Whole-process wall time (`/usr/bin/time`) and the build and trace phase (`--stats` "
      "`seconds.total` less parse, evaluate and write: the scene's geometry, the seed map, camera "
      "rays, shading, shadow and reflection rays), 1 and 2 threads. (`seconds.render` alone would "
      "not compare: with two threads it holds the seed map's build, which runs beside the tracing; "
      "with one it does not.) "
      "Speed-up = time with 1 thread / time with 2; on a machine with other load, two threads "
      "cannot show their scaling (see the load average above).\n")
print("| threads | wall s | build + trace s | CPU s |\n|---|---|---|---|")
for t in (1, 2):
    print(f"| {t} | {mm(vals('d', 'wall', threads=t))} | {mm(vals('d', 'trace', threads=t))} | "
          f"{mm(vals('d', 'cpu', threads=t))} |")
w1, w2 = vals("d", "wall", threads=1), vals("d", "wall", threads=2)
r1, r2 = vals("d", "trace", threads=1), vals("d", "trace", threads=2)
print(f"\n| speed-up, 2 threads | medians | best runs | target ≥ 1.8 |\n|---|---|---|---|")
print(f"| whole process | {med(w1)/med(w2):.2f} | {min(w1)/min(w2):.2f} | {mark(med(w1)/med(w2) >= 1.8)} |")
print(f"| build + trace | {med(r1)/med(r2):.2f} | {min(r1)/min(r2):.2f} | {mark(med(r1)/med(r2) >= 1.8)} |")
print()

# (e) issue 22's whole-process rows
esizes = []
for f, _, d in rows:
    if f == "e" and d["size"] not in esizes: esizes.append(d["size"])
if esizes:
    print("### (e) the camera methods as whole processes (issue 22)\n")
    print("`teapot_minimal` (above), `--threads 1`, one process per method and run: CPU is user+sys "
          "of the whole process, peak memory its maximum resident set (`/usr/bin/time`); `auto` is "
          "nsc's default (docs/methods.md, \"Choosing the camera method\"). Ratios are taken within "
          "each run, then the median and the best (lowest) over the runs. Targets: seedmap ≤ 1.0 × "
          "martin and clip at 512², ≤ 0.6 × martin at 1080p; the default ≤ 0.5 × POV-Ray.\n")
    print("| size | seedmap CPU s | martin CPU s | clip CPU s | auto CPU s | POV-Ray CPU s | peak MB seedmap / martin / clip / auto / POV-Ray |")
    print("|---|---|---|---|---|---|---|")
    for sz in esizes:
        cells = [mm(vals("e", "cpu", size=sz, tool=t)) for t in ("seedmap", "martin", "clip", "auto", "povray")]
        mem = " / ".join(f"{med([x / 1024 for x in vals('e', 'rss_kb', size=sz, tool=t)]):.0f}"
                         for t in ("seedmap", "martin", "clip", "auto", "povray"))
        print(f"| {sz} | " + " | ".join(cells) + f" | {mem} |")
    print("\n| size | seedmap / martin | seedmap / clip | auto / POV-Ray | seedmap / martin, peak RSS |")
    print("|---|---|---|---|---|")
    def run_ratios(sz, a, b, key="cpu"):
        out = []
        for r in range(1, RUNS + 1):
            x = [float(d[key]) for rr, d in sel("e", size=sz, tool=a) if rr == r]
            y = [float(d[key]) for rr, d in sel("e", size=sz, tool=b) if rr == r]
            if x and y: out.append(x[0] / y[0])
        return out
    for sz in esizes:
        print(f"| {sz} | {mm(run_ratios(sz, 'seedmap', 'martin'))} | {mm(run_ratios(sz, 'seedmap', 'clip'))} | "
              f"{mm(run_ratios(sz, 'auto', 'povray'))} | {mm(run_ratios(sz, 'seedmap', 'martin', 'rss_kb'))} |")
    print("\nThe seed map's phases in these runs (`--stats`, wall seconds, median / min):\n")
    print("| size | GL load | GL context | raster | tessellate | build | render |\n|---|---|---|---|---|---|---|")
    for sz in esizes:
        w = dict(size=sz, tool="seedmap")
        print(f"| {sz} | " + " | ".join(mm(vals("e", k, **w)) for k in
                                         ("gl_load", "gl_context", "raster", "tessellate", "build", "render")) + " |")
    print()

if os.path.exists(os.path.join(E["WORK"], "micro.txt")):
    print("### Kernel micro-benchmarks (`nsc_micro_bench`, one run)\n")
    print("```sh\n" + open(os.path.join(E["WORK"], "micro.cmd")).read().rstrip("\n") + "\n```\n")
    print("```\n" + open(os.path.join(E["WORK"], "micro.txt")).read().rstrip("\n") + "\n```\n")
else:
    print("The kernel micro-benchmarks were not run: the build has no `nsc_micro_bench` "
          "(Google Benchmark was missing when it was configured).\n")
# commands
print("### The commands\n")
print(f"Each ran {RUNS} times, the configurations interleaved run by run; `$WORK` is the script's "
      "temporary folder (under /tmp, where POV-Ray's default I/O security lets it write).\n")
names = {"a": "(a), (c)", "b": "(b)", "d": "(d)", "e": "(e)"}
work = E["WORK"]
for fig in ("a", "b", "d", "e"):
    print(f"{names[fig]}:\n\n```sh")
    for line in open(E["CMDS"]):
        f, cmd = line.rstrip("\n").split("\t", 1)
        if f == fig:
            cmd = cmd.replace(work, "$WORK").replace("(cd WORK", "(cd $WORK")
            print(f"/usr/bin/time -f '%U %S %e %M' {cmd}" if fig != "a" else cmd)
    print("```\n")
print("`$WORK/teapot_minimal.pov`, the scene of (b):\n\n```pov")
print(open(os.path.join(work, "teapot_minimal.pov")).read().rstrip("\n"))
print("```")
EOF

# Slot the generated part into OUT between its markers, or write it alone.
python3 - "$OUT" "$WORK/report.md" <<'EOF'
import os, re, sys
out, gen = sys.argv[1], open(sys.argv[2]).read()
begin, end = "<!-- targets:begin -->", "<!-- targets:end -->"
block = begin + "\n" + gen.rstrip("\n") + "\n" + end
text = open(out).read() if os.path.exists(out) else ""
# The markers count only alone on their line (prose may mention them).
m = re.search("^" + re.escape(begin) + "$.*?^" + re.escape(end) + "$", text, re.S | re.M)
if m:
    text = text[:m.start()] + block + text[m.end():]
else:
    text = block + "\n"
tmp = out + ".tmp"
with open(tmp, "w") as f:
    f.write(text)
os.replace(tmp, out)
EOF
cat "$WORK/report.md"
echo "targets.sh: wrote $OUT in ${elapsed} s" >&2
