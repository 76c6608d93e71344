#!/bin/sh
# Smoke test of `nsc bench --quick` (seconds): the CSV and JSON have one row per method and
# setting with the expected columns, the reference agrees with clip, and deliberately broken
# settings (a 1-segment mesh) show up as lower accuracy.
#   bench_smoke.sh NSC SCENE_DIR
set -eu
NSC=$1
DIR=$2
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
"$NSC" bench "$DIR/bench_smoke.nsc" --quick --width 48 --height 48 --threads 2 \
    --methods clip,mesh --sweep clip:tolerance=1e-7 --sweep mesh:segments=1,32 \
    -o "$OUT" > "$OUT/stdout.txt" 2> "$OUT/stderr.txt" || { cat "$OUT/stderr.txt"; exit 1; }
python3 - "$OUT" <<'PY'
import csv, json, math, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(out + "/results.csv")))
doc = json.load(open(out + "/results.json"))
def fail(msg):
    print("bench smoke: " + msg)
    sys.exit(1)
keys = [(r["method"], r["parameter"], float(r["value"])) for r in rows]
want = [("clip", "tolerance", 1e-7), ("mesh", "segments", 1.0), ("mesh", "segments", 32.0)]
if keys != want: fail("CSV rows %s, expected %s" % (keys, want))
if len(doc["rows"]) != 3: fail("JSON has %d rows, expected 3" % len(doc["rows"]))
for k in ("cpu", "nproc", "load_average_before"):
    if k not in doc["machine"]: fail("JSON machine lacks " + k)
for col in ("total_s_median", "total_s_min", "total_s_max", "trace_s_median", "shade_s_median",
            "camera_build_s_median", "failure_rate", "pixel_error_p99", "point_error_p99",
            "normal_error_p99_deg", "psnr_db", "peak_rss_mb", "threads", "date"):
    if col not in rows[0]: fail("CSV lacks column " + col)
if any(r["scene"] != "bench_smoke" or r["threads"] != "2" or r["width"] != "48" for r in rows):
    fail("scene, threads or size not recorded")
good, coarse, fine = rows
if int(good["reference_nurbs_px"]) < 100: fail("too few NURBS pixels: " + good["reference_nurbs_px"])
if float(good["failure_rate"]) != 0 or float(good["pixel_error_p99"]) > 1e-6:
    fail("clip at its default tolerance disagrees with the reference: %s" % good)
if not float(fine["pixel_error_p99"]) > 100 * max(float(good["pixel_error_p99"]), 1e-12):
    fail("a 32-segment mesh is as accurate as clip: %s vs %s" % (fine["pixel_error_p99"], good["pixel_error_p99"]))
if not float(coarse["pixel_error_p99"]) > 10 * float(fine["pixel_error_p99"]):
    fail("a 1-segment mesh is not less accurate than a 32-segment one: %s vs %s" %
         (coarse["pixel_error_p99"], fine["pixel_error_p99"]))
if not float(coarse["failure_rate"]) > float(fine["failure_rate"]):
    fail("a 1-segment mesh does not fail more often than a 32-segment one")
if not (float(good["rmse"]) < float(coarse["rmse"])):
    fail("the 1-segment mesh image is not further from the reference than clip's")
print("bench smoke: ok (%d rows)" % len(rows))
PY
