#!/usr/bin/env bash
# shadow_cost.sh NSC [WxH...]: the shadow rays' cost on issue 6's teapot scene (the heredoc of
# tests/bench/targets.sh), light maps (--secondary-method seedmap) against clip, one thread.
# Prints per size and configuration: whole-process CPU (user+sys, /usr/bin/time), peak RSS,
# the --stats light-map timings, and callgrind's instruction counts, which a loaded machine
# does not disturb: the whole process and Integrator::ShadowRay inclusive (every shadow ray:
# the light map's query, Occluded and clip), plus SceneGeometry::BuildLightMaps (tessellation,
# raster). RUNS (default 3) timed runs per configuration, interleaved; CALLGRIND=0 skips it.
set -eu
NSC=$(realpath "$1")
shift
SIZES=("$@")
[ ${#SIZES[@]} -gt 0 ] || SIZES=(512x512 1920x1080)
RUNS=${RUNS:-3}
TEAPOT_DIR=${POV_TEAPOT_DIR:-/usr/share/doc/povray/examples/advanced/teapot}
INCLUDE=${POV_INCLUDE:-/usr/share/povray-3.7/include}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
scene() {  # light-source modifiers
    cat <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Teapot_Texture = texture { pigment { color rgb <0.7, 0.12, 0.06> } finish { phong 0.6 } };
#declare Teapot_Orientation = <-90, 0, 0>;
#include "teapot.inc"
camera { location <0, 5, -9> look_at <0, 1.2, 0> right x*image_width/image_height angle 45 }
light_source { <-6, 12, -8> color rgb 1 $1 }
plane { y, 0 pigment { color rgb 0.7 } }
POV
}
scene "" >"$WORK/teapot_minimal.pov"
scene shadowless >"$WORK/teapot_shadowless.pov"
run() {  # size config -> nsc command
    local w=${1%x*} h=${1#*x} cfg=$2 file=teapot_minimal method=clip
    case $cfg in
        lightmap) method=seedmap ;;
        noshadow) file=teapot_shadowless ;;
    esac
    echo "$NSC" render "$WORK/$file.pov" -o "$WORK/$cfg.$1.png" --width "$w" --height "$h" \
        --threads 1 --quiet --stats "$WORK/$cfg.$1.json" --secondary-method "$method" \
        -I "$TEAPOT_DIR" -I "$INCLUDE"
}
for size in "${SIZES[@]}"; do
    echo "== $size, --threads 1"
    for r in $(seq "$RUNS"); do
        for cfg in clip lightmap noshadow; do
            # shellcheck disable=SC2046
            /usr/bin/time -f '%U %S %M' -o "$WORK/time" $(run "$size" "$cfg")
            read -r u s m <"$WORK/time"
            python3 - "$WORK/$cfg.$size.json" "$cfg" "$r" "$u" "$s" "$m" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
t, c = j.get("timings", {}), j.get("counters", {})
cpu = float(sys.argv[4]) + float(sys.argv[5])
extra = ""
if sys.argv[2] == "lightmap":
    extra = " raster %.4f tess %.4f ctx %.4f rays %d hits %d clear_proved %d fallbacks %d" % (
        t.get("lightmap.raster", 0), t.get("lightmap.tessellate", 0),
        t.get("lightmap.gl_context", 0), c.get("lightmap.rays", 0), c.get("lightmap.hits", 0),
        c.get("lightmap.clear_proved", 0), c.get("lightmap.fallbacks", 0))
print("run %s %-9s cpu %.3f s rss %d MB render %.3f%s" % (
    sys.argv[3], sys.argv[2], cpu, int(sys.argv[6]) // 1024, j["seconds"].get("render", 0), extra))
PY
        done
    done
    cmp -s "$WORK/clip.$size.png" "$WORK/lightmap.$size.png" && echo "images: identical" ||
        echo "images: DIFFERENT"
    if [ "${CALLGRIND:-1}" != 0 ]; then
        for cfg in clip lightmap noshadow; do
            # shellcheck disable=SC2046
            LP_NUM_THREADS=0 valgrind --tool=callgrind --callgrind-out-file="$WORK/cg.$cfg" \
                $(run "$size" "$cfg") 2>"$WORK/cg.$cfg.log"
            total=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$WORK/cg.$cfg.log")
            incl=$(callgrind_annotate --inclusive=yes "$WORK/cg.$cfg" 2>/dev/null |
                   tr -d ',' | awk '/Integrator::ShadowRay\(/ {s=$1} /SceneGeometry::BuildLightMaps/ {b=$1}
                                     END {printf "%s %s", (s == "" ? 0 : s), (b == "" ? 0 : b)}')
            echo "callgrind $cfg: process $total Ir, ShadowRay inclusive ${incl% *} Ir, BuildLightMaps ${incl#* } Ir"
        done
    fi
done
