#!/usr/bin/env python3
"""Builds docs/evaluation.md and docs/images/eval/*.png from the output of evaluate.sh.

    make_report.py OUT_DIR ROOT [SECONDS]

Tables and the scaling charts are made here from the results files; the per-scene Pareto
charts and the paper comparison were drawn by `nsc bench` itself and are copied. The page is
tests/bench/evaluation.md.in with its @PLACEHOLDERS@ replaced: the hand-written analysis lives
in the template, the figures come from this run.
"""
import csv
import glob
import json
import math
import os
import shutil
import subprocess
import sys

out, root = sys.argv[1], sys.argv[2]
seconds = sys.argv[3] if len(sys.argv) > 3 else "?"
images = os.path.join(root, "docs", "images", "eval")
charts = os.path.join(out, "charts")
os.makedirs(images, exist_ok=True)
os.makedirs(charts, exist_ok=True)
SCENES = ["teapot", "duck", "phone", "machine_part"]
PAPER = {"duck": (5.578, 6.437), "phone": (4.297, 5.422), "machine_part": (1.890, 2.203)}


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def load_csvs(pattern):
    rows = []
    for path in sorted(glob.glob(pattern)):
        with open(path) as f:
            rows.extend(csv.DictReader(f))
    return rows


def g(x, digits=3):
    """A number for a table: 3 significant digits, '—' when missing."""
    if x is None or x == "":
        return "—"
    x = float(x)
    if math.isnan(x):
        return "—"
    if math.isinf(x):
        return "∞"
    if x == 0:
        return "0"
    return "%.*g" % (digits, x)


def pct(x):
    return "—" if x is None else "%.3g %%" % (100 * float(x))


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


def camera_cost(r):
    return float(r["camera_cost_s"])


sweep = load_json(os.path.join(out, "sweep", "results.json")) or {"rows": [], "machine": {}}
paper = load_json(os.path.join(out, "paper", "results.json")) or {"rows": [], "machine": {}}
machine = sweep.get("machine", {})

# ---- the sweep: one table per scene, the Pareto summary ----
sweep_tables, pareto_lines = [], []
for scene in SCENES:
    rows = [r for r in sweep["rows"] if r["scene"] == scene]
    if not rows:
        continue
    body = []
    for r in rows:
        body.append([
            r["method"], r["parameter"], g(r["value"]) + (" (default)" if r["default"] else ""),
            g(r["camera_cost_s"]), g(r["camera_build_s_median"]), g(r["trace_s_median"]),
            g(r["total_s_median"]) + " [" + g(r["total_s_min"]) + ", " + g(r["total_s_max"]) + "]",
            g(r["pixel_error_p99"]), g(r["point_error_max"]), pct(r["failure_rate"]),
            "%s / %s / %s" % (r["holes_px"], r["wrong_roots_px"], r["false_hits_px"]),
            g(r["normal_error_p99_deg"]), g(r["psnr_db"]), "**yes**" if r["pareto"] else "",
        ])
    w, h = rows[0]["width"], rows[0]["height"]
    sweep_tables.append("### %s (%s×%s, %s runs, %s thread)\n\n![%s](images/eval/%s_pareto.png)\n\n%s" % (
        scene, w, h, rows[0]["runs"], rows[0]["threads"], scene, scene,
        table(["method", "parameter", "value", "camera cost s", "build s", "trace s",
               "total s median [min, max]", "pixel error p99", "point error max", "failures",
               "holes / wrong roots / false hits", "normal p99 °", "PSNR dB", "Pareto"], body)))
    front = [r for r in rows if r["pareto"]]
    seed = [r for r in rows if r["method"] == "seedmap"]
    seed_front = [r for r in seed if r["pareto"]]
    default = next((r for r in seed if r["default"]), None)
    line = "- **%s**: Pareto front (by camera cost) " % scene
    line += ", ".join("%s %s=%s" % (r["method"], r["parameter"], g(r["value"]))
                      for r in sorted(front, key=camera_cost))
    line += ". seedmap settings on the front: %d of %d" % (len(seed_front), len(seed))
    if default is not None:
        if default["pareto"]:
            line += "; the default is on it."
        else:
            dominators = [r for r in rows if camera_cost(r) <= camera_cost(default)
                          and r["pixel_error_p99"] <= default["pixel_error_p99"]
                          and r["failure_rate"] <= default["failure_rate"] and r is not default]
            line += "; the default is not, dominated by " + ", ".join(
                "%s %s=%s (%s s, p99 %s, failures %s)" % (
                    r["method"], r["parameter"], g(r["value"]), g(r["camera_cost_s"]),
                    g(r["pixel_error_p99"]), pct(r["failure_rate"])) for r in dominators[:4]) + "."
    pareto_lines.append(line)

# ---- the paper: Table 2 and 3 beside ours ----
paper_rows = []
for scene in SCENES:
    rs = {r["method"]: r for r in paper["rows"] if r["scene"] == scene and r["default"]}
    if "seedmap" not in rs or "martin" not in rs:
        continue
    s, m = rs["seedmap"], rs["martin"]
    ratio_trace = s["trace_s_median"] / m["trace_s_median"] if m["trace_s_median"] else float("nan")
    ratio_cost = s["camera_cost_s"] / m["camera_cost_s"] if m["camera_cost_s"] else float("nan")
    ratio_total = s["total_s_median"] / m["total_s_median"] if m["total_s_median"] else float("nan")
    p = PAPER.get(scene)
    paper_rows.append([
        scene,
        "%s / %s" % (g(p[0], 4), g(p[1], 4)) if p else "—",
        "%.1f %%" % (100 * p[0] / p[1]) if p else "—",
        "%s / %s" % (g(s["trace_s_median"]), g(m["trace_s_median"])),
        "**%.1f %%**" % (100 * ratio_trace),
        "%s / %s" % (g(s["camera_cost_s"]), g(m["camera_cost_s"])), "%.1f %%" % (100 * ratio_cost),
        "%s / %s" % (g(s["total_s_median"]), g(m["total_s_median"])), "%.1f %%" % (100 * ratio_total),
        "%s / %s" % (pct(s["failure_rate"]), pct(m["failure_rate"])),
    ])
paper_table = table(["scene", "paper Table 2: proposed / Martin s", "paper Table 3: % of Martin",
                     "ours: trace s seedmap / martin", "ours: trace % of martin",
                     "camera cost s (build + trace)", "% of martin", "whole render s", "% of martin",
                     "failures seedmap / martin"], paper_rows)
paper_note = ""
if paper["rows"]:
    r0 = paper["rows"][0]
    paper_note = "%s×%s, %s runs (median), %s thread." % (r0["width"], r0["height"], r0["runs"], r0["threads"])

# ---- scaling ----
def scaling(pattern, key, label, name):
    rows = load_csvs(pattern)
    data = {}
    for r in rows:
        x = int(r["nurbs_instances"]) if key == "patches" else int(r["width"]) * int(r["height"])
        # Pixels whose camera hit is a NURBS surface: what the seed map's work should follow.
        px = int(r.get("nurbs_px") or 0)
        data.setdefault(r["method"], []).append((x, float(r["total_s_median"]),
                                                 float(r["camera_cost_s"]), float(r["peak_rss_mb"]),
                                                 float(r["camera_build_s_median"]), px))
    if not data:
        return "(no data)", None
    xs = sorted({p[0] for v in data.values() for p in v})
    methods = [m for m in ["seedmap", "martin", "clip", "mesh"] if m in data]
    body = []
    pixels = {}  # x -> covered pixels (the first method's: every exact method covers the same)
    for m in methods:
        for p in data[m]:
            pixels.setdefault(p[0], p[5])
    with_pixels = any(pixels.values())
    for x in xs:
        cells = [("%d" % x) if key == "patches" else "%d²" % round(math.sqrt(x))]
        if with_pixels:
            cells.append("%d" % pixels.get(x, 0))
        for m in methods:
            p = next((q for q in data[m] if q[0] == x), None)
            cells.append("%s / %s / %s" % (g(p[1]), g(p[2]), g(p[3], 4)) if p else "—")
        body.append(cells)
    for m in methods:
        with open(os.path.join(charts, "%s_%s.dat" % (name, m)), "w") as f:
            for p in sorted(data[m]):
                f.write("%d %g %g %g %g %d\n" % p)
    png = os.path.join(images, name + ".png")
    gp = os.path.join(charts, name + ".gp")
    with open(gp, "w") as f:
        f.write("set terminal pngcairo size 900,800 font 'sans,10'\nset output '%s'\ncd '%s'\n" % (png, charts))
        f.write("set multiplot layout %d,1 title \"%s\\n%s, %s cores, %s\"\n" % (
            3 if with_pixels else 2, label, machine.get("cpu", "?"), machine.get("nproc", "?"),
            sweep.get("date", "?")))
        f.write("set logscale xy\nset grid\nset key left top\nset xlabel '%s'\n" % (
            "NURBS patches" if key == "patches" else "pixels"))
        f.write("set ylabel 'seconds'\nplot " + ", \\\n     ".join(
            "'%s_%s.dat' using 1:2 with linespoints lc %d pt %d title '%s total', "
            "'%s_%s.dat' using 1:3 with linespoints lc %d pt %d dt 2 title '%s camera cost'" % (
                name, m, i + 1, i + 1, m, name, m, i + 1, i + 1, m) for i, m in enumerate(methods)) + "\n")
        if with_pixels:
            # The same costs against the pixels the NURBS surfaces cover: work that follows the
            # pixels grows along this axis, not along the patch count's. Points, not lines: the
            # pixel count need not grow with the patch count.
            f.write("set key right top\nset xlabel 'pixels covered by NURBS surfaces'\nplot " + ", \\\n     ".join(
                "'%s_%s.dat' using 6:2 with points lc %d pt %d title '%s total', "
                "'%s_%s.dat' using 6:3 with points lc %d pt %d title '%s camera cost'" % (
                    name, m, i + 1, i + 1, m, name, m, i + 1, i + 1, m) for i, m in enumerate(methods)) + "\n")
            f.write("set key left top\nset xlabel '%s'\n" % ("NURBS patches" if key == "patches" else "pixels"))
        f.write("set ylabel 'peak resident memory, MB'\nunset logscale y\nset logscale x\nplot " + ", \\\n     ".join(
            "'%s_%s.dat' using 1:4 with linespoints lc %d pt %d title '%s'" % (name, m, i + 1, i + 1, m)
            for i, m in enumerate(methods)) + "\nunset multiplot\n")
    ok = shutil.which("gnuplot") and subprocess.call(["gnuplot", gp]) == 0
    header = (["patches" if key == "patches" else "image"] + (["covered px"] if with_pixels else []) +
              [m + ": total s / camera s / peak MB" for m in methods])
    return table(header, body), (png if ok else None)


patch_table, patch_png = scaling(os.path.join(out, "patches", "*", "results.csv"), "patches",
                                 "scaling with the patch count (a grid of bicubic bumps)", "scaling_patches")
size_table, size_png = scaling(os.path.join(out, "size", "*", "results.csv"), "size",
                               "scaling with the image size (teapot)", "scaling_size")

# ---- copy nsc bench's charts ----
for scene in SCENES:
    src = os.path.join(out, "sweep", scene + "_pareto.png")
    if os.path.exists(src):
        shutil.copy(src, images)
src = os.path.join(out, "paper", "paper_comparison.png")
if os.path.exists(src):
    shutil.copy(src, images)

stability = "(the stability suite did not run)"
path = os.path.join(out, "stability", "stability.md")
if os.path.exists(path):
    stability = open(path).read().strip()

load_before = machine.get("load_average_before", "?")
load_after = machine.get("load_average_after", "?")
machine_text = ("%s, `nproc` = %s, %.0f GB RAM; load average (1, 5, 15 min) %s when the sweep "
                "began and %s when it ended. The whole evaluation took %s s." % (
                    machine.get("cpu", "?"), machine.get("nproc", "?"), machine.get("memory_gb", 0),
                    load_before, load_after, seconds))
charts_missing = "" if shutil.which("gnuplot") else "\n\n**gnuplot was not installed: charts were skipped.**"

with open(os.path.join(root, "tests", "bench", "evaluation.md.in")) as f:
    page = f.read()
for key, value in {
    "@DATE@": sweep.get("date", "?"),
    "@MACHINE@": machine_text + charts_missing,
    "@SWEEP_TABLES@": "\n\n".join(sweep_tables) or "(no sweep results)",
    "@PARETO_SUMMARY@": "\n".join(pareto_lines) or "(no sweep results)",
    "@PAPER_TABLE@": paper_table,
    "@PAPER_NOTE@": paper_note,
    "@SCALING_PATCHES_TABLE@": patch_table,
    "@SCALING_SIZE_TABLE@": size_table,
    "@STABILITY_TABLE@": stability,
}.items():
    page = page.replace(key, value)
with open(os.path.join(root, "docs", "evaluation.md"), "w") as f:
    f.write(page)
print(os.path.join(root, "docs", "evaluation.md"))
