#!/usr/bin/env bash
# compare_methods.sh BUILD_DIR OUT_DIR [SCENE...]
#
# Renders the four example scenes at 512x512 with each camera method (seedmap, martin, clip,
# mesh; secondary rays on the default) and with seedmap camera rays plus each
# --secondary-method (clip, martin, mesh). Collects, from --stats, the camera-method build time,
# the render-phase time and counters, and the whole-process CPU seconds (/usr/bin/time); compares
# every AOV against the clip/clip render (Z, objectid, hit/miss, P) and every PNG against it
# (idiff). Prints a table and writes OUT_DIR/results.csv and OUT_DIR/ratios.csv.
# CONFIGS="CAM_SEC ..." overrides the configurations; it must include clip_clip (the reference).
# Needs oiiotool, idiff, python3 (standard library only) and /usr/bin/time.
#
# The seedmap/martin ratio is taken from renders made in this one run, back to back, with the
# same secondary method (clip, and again mesh, the cheaper one, which dilutes less), so machine load hits both alike; it is the render phase (camera
# rays + shading + the identical secondary rays) plus the camera method's build.
set -euo pipefail
BUILD=${1:?usage: compare_methods.sh BUILD_DIR OUT_DIR [SCENE...]}
OUT=${2:?usage: compare_methods.sh BUILD_DIR OUT_DIR [SCENE...]}
shift 2
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
NSC="$BUILD/nsc"
SCENES=("$@")
[ ${#SCENES[@]} -eq 0 ] && SCENES=(teapot duck phone machine_part)
W=512; H=512
mkdir -p "$OUT"
command -v oiiotool >/dev/null || { echo "oiiotool not found" >&2; exit 1; }
command -v idiff >/dev/null || { echo "idiff not found" >&2; exit 1; }
[ -x "$NSC" ] || { echo "no nsc in $BUILD" >&2; exit 1; }

# config name -> "camera secondary"; clip_clip is the reference.
CONFIGS=(${CONFIGS:-clip_clip seedmap_clip martin_clip mesh_clip seedmap_martin seedmap_mesh martin_mesh martin_martin mesh_mesh})

render() {  # scene config
    local s=$1 c=$2 cam=${2%_*} sec=${2#*_}
    local base="$OUT/$s.$c"
    /usr/bin/time -f "%U %S %e %M" -o "$base.time" \
        "$NSC" render "$ROOT/examples/$s.nsc" -o "$base.png" --width $W --height $H \
        --quiet --stats "$base.json" --aov "$base.exr" \
        --nurbs-method "$cam" --secondary-method "$sec" -I "$ROOT/stdlib" \
        >"$base.log" 2>&1 || { echo "render failed: $s $c (see $base.log)" >&2; return 1; }
    # A text dump of the channels the accuracy check needs.
    oiiotool "$base.exr" --ch A,Z,objectid,method,P.X,P.Y,P.Z -o "$base.sub.exr"
    oiiotool --dumpdata "$base.sub.exr" >"$base.dump"
    oiiotool --info -v "$base.sub.exr" | sed -n 's/^ *channel list: //p' >"$base.channels"
    rm -f "$base.sub.exr"
}

for s in "${SCENES[@]}"; do
    for c in "${CONFIGS[@]}"; do
        echo "render $s $c" >&2
        render "$s" "$c"
    done
    # the image error against clip/clip: pixels over 4/255 and 1/255
    for c in "${CONFIGS[@]}"; do
        idiff -fail 0.0157 -warn 0.0039 "$OUT/$s.clip_clip.png" "$OUT/$s.$c.png" \
            >"$OUT/$s.$c.idiff" 2>&1 || true
    done
done

python3 - "$OUT" "${SCENES[*]}" "${CONFIGS[*]}" <<'PY'
import json, math, re, sys, csv
out, scenes, configs = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()

def load_dump(base):
    names = [n.strip() for n in open(base + ".channels").read().strip().split(",")]
    rows = []
    for line in open(base + ".dump"):
        if "Pixel (" not in line:
            continue
        vals = [float(x) for x in line.split(":", 1)[1].split()]
        rows.append(dict(zip(names, vals)))
    return rows

def idiff_over(base):
    txt = open(base + ".idiff").read()
    m = re.findall(r"(\d+) pixels \(([\d.e+-]+)%\) over ([\d.e+-]+)", txt)
    d = {float(t): float(p) for _, p, t in m}
    return d.get(0.0157, 0.0), d.get(0.0039, 0.0)

results, ratios = [], []
for s in scenes:
    ref = load_dump(f"{out}/{s}.clip_clip")
    refNurbs = [r for r in ref if r["method"] != 0]
    # the scale: the diagonal of the box of the reference NURBS hit points
    if refNurbs:
        lo = [min(r[k] for r in refNurbs) for k in ("P.X", "P.Y", "P.Z")]
        hi = [max(r[k] for r in refNurbs) for k in ("P.X", "P.Y", "P.Z")]
        diag = math.dist(lo, hi)
    else:
        diag = 1.0
    per = {}
    for c in configs:
        base = f"{out}/{s}.{c}"
        st = json.load(open(base + ".json"))
        user, sys_, wall, rss = open(base + ".time").read().split()[-4:]
        rows = load_dump(base)
        refHitsNurbs = sum(1 for r in ref if r["method"] != 0)
        disagree = 0; both = 0; within = 0; maxErr = 0.0; idDiff = 0
        for a, b in zip(ref, rows):
            an, bn = a["method"] != 0, b["method"] != 0
            if not an and not bn:
                continue
            if an != bn or (a["A"] > 0) != (b["A"] > 0):
                disagree += 1
                continue
            if a["objectid"] != b["objectid"]:
                idDiff += 1
                continue
            both += 1
            e = math.dist((a["P.X"], a["P.Y"], a["P.Z"]), (b["P.X"], b["P.Y"], b["P.Z"])) / diag
            maxErr = max(maxErr, e)
            if e <= 1e-6:
                within += 1
        over4, over1 = idiff_over(base)
        sec = st.get("seconds", {}); tim = st.get("timings", {})
        cnt = st.get("counters", {})
        cam = c.split("_")[0]
        keep = {k: v for k, v in cnt.items() if not k.startswith("render.")}
        row = dict(scene=s, config=c, camera=cam, secondary=c.split("_")[1],
                   build_camera_s=round(tim.get("build.camera_method", 0), 4),
                   build_secondary_s=round(tim.get("build.secondary_method", 0), 4),
                   render_s=round(sec.get("render", 0), 4), total_s=round(sec.get("total", 0), 4),
                   cpu_s=round(float(user) + float(sys_), 3), peak_rss_mb=round(int(rss) / 1024, 1),
                   nurbs_px_ref=refHitsNurbs, hitmiss_px=disagree, objectid_px=idDiff,
                   p_within_1e6_pct=round(100.0 * within / both, 3) if both else 100.0,
                   p_max_rel=f"{maxErr:.2e}", png_over4_pct=over4, png_over1_pct=over1,
                   counters=" ".join(f"{k}={v}" for k, v in sorted(keep.items())))
        results.append(row); per[c] = row
    for secName in ("clip", "mesh"):
        sm, ma = per.get("seedmap_" + secName), per.get("martin_" + secName)
        if not (sm and ma):
            continue
        ratios.append(dict(scene=s, secondary=secName,
            seedmap_render_s=sm["render_s"], martin_render_s=ma["render_s"],
            render_ratio=round(sm["render_s"] / ma["render_s"], 3) if ma["render_s"] else "",
            seedmap_build_render_s=round(sm["render_s"] + sm["build_camera_s"], 4),
            martin_build_render_s=round(ma["render_s"] + ma["build_camera_s"], 4),
            build_render_ratio=round((sm["render_s"] + sm["build_camera_s"]) /
                                     (ma["render_s"] + ma["build_camera_s"]), 3),
            cpu_ratio=round(sm["cpu_s"] / ma["cpu_s"], 3) if ma["cpu_s"] else ""))

def write(path, rows):
    if not rows: return
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n"); w.writeheader(); w.writerows(rows)
write(f"{out}/results.csv", results)
write(f"{out}/ratios.csv", ratios)

cols = ["scene", "config", "build_camera_s", "build_secondary_s", "render_s", "cpu_s",
        "peak_rss_mb", "hitmiss_px", "objectid_px", "p_within_1e6_pct", "p_max_rel",
        "png_over4_pct", "png_over1_pct"]
print("| " + " | ".join(cols) + " |"); print("|" + "---|" * len(cols))
for r in results:
    print("| " + " | ".join(str(r[c]) for c in cols) + " |")
print()
if ratios:
    rc = list(ratios[0].keys())
    print("| " + " | ".join(rc) + " |"); print("|" + "---|" * len(rc))
    for r in ratios:
        print("| " + " | ".join(str(r[c]) for c in rc) + " |")
print()
print("counters:")
for r in results:
    print(f"{r['scene']} {r['config']}: {r['counters']}")
PY
