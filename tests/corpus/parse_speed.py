#!/usr/bin/env python3
"""Parse speed on POV-Ray's example scenes: the CPU nsc spends checking every scene against
the time POV-Ray itself reports for its parse phase of the same scenes.

  parse_speed.py --nsc NSC [--povray povray] [--examples DIR] [--include DIR] [--jobs N]

nsc: the user+system CPU of `nsc check` per scene (process start-up included), as the corpus
check runs it. POV-Ray: the "Parse Time" its statistics print (its start-up, INI reading and rendering
excluded, which favours POV-Ray; +Q0 keeps its render short). Both at 160x120, since scenes build what the image size asks
for. Only the scenes both programs
parse count. Prints both sums and their ratio; a benchmark, not a test: it always exits 0
(77 without povray or the examples).
"""
import argparse
import concurrent.futures
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile

DEFAULT_EXAMPLES = "/usr/share/doc/povray/examples"
DEFAULT_INCLUDE = "/usr/share/povray-3.7/include"


# Both programs see the same image size: scenes build what image_width and image_height ask for
# (the mesh_camera demos build a mesh of one camera ray per pixel).
WIDTH, HEIGHT = 160, 120


def nsc_cpu(nsc, scene, include):
    ini = os.path.splitext(scene)[0] + ".ini"
    cmd = [nsc, "check", scene] + ([ini] if os.path.exists(ini) else []) + [
        "-I", os.path.dirname(scene), "-I", include, "--width", str(WIDTH), "--height",
        str(HEIGHT)]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run(cmd, capture_output=True, stdin=subprocess.DEVNULL, timeout=120)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return p.returncode == 0, cpu


def povray_parse(povray, scene, include):
    folder = os.path.dirname(scene)
    ini = os.path.splitext(scene)[0] + ".ini"
    with tempfile.TemporaryDirectory(prefix="nsc-speed-") as work:
        cmd = [povray] + ([ini] if os.path.exists(ini) else []) + [
            "+I" + scene, "+L" + folder, "+L" + include, "+W%d" % WIDTH, "+H%d" % HEIGHT, "-A",
            "+Q0", "-D", "-F", "+WT1", "+SF1", "+EF1"] if os.path.exists(ini) else [
            povray, "+I" + scene, "+L" + folder, "+L" + include, "+W%d" % WIDTH,
            "+H%d" % HEIGHT, "-A", "+Q0", "-D", "-F", "+WT1"]
        try:
            p = subprocess.run(cmd, cwd=folder, capture_output=True, stdin=subprocess.DEVNULL,
                               timeout=300, env=dict(os.environ, HOME=work))
        except subprocess.TimeoutExpired:
            return False, 0.0
    text = (p.stdout + p.stderr).decode("utf-8", "replace")
    m = re.search(r"Parse Time:.*\(([\d.]+) seconds\)", text)
    return p.returncode == 0 and m is not None, float(m.group(1)) if m else 0.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nsc", required=True)
    ap.add_argument("--povray", default=shutil.which("povray"))
    ap.add_argument("--examples", default=DEFAULT_EXAMPLES)
    ap.add_argument("--include", default=DEFAULT_INCLUDE)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    if not a.povray or not os.path.isdir(a.examples):
        print("SKIPPED: POV-Ray 3.7 or its examples are not installed")
        return 77
    with tempfile.TemporaryDirectory(prefix="nsc-speed-") as work:
        # Both in copies: scenes write data files beside themselves.
        pov_tree, nsc_tree = os.path.join(work, "p"), os.path.join(work, "n")
        shutil.copytree(a.examples, pov_tree, symlinks=True)
        shutil.copytree(a.examples, nsc_tree, symlinks=True)
        rel = sorted(os.path.relpath(os.path.join(d, f), nsc_tree)
                     for d, _, files in os.walk(nsc_tree) for f in files if f.endswith(".pov"))
        # nsc alone first (its CPU is measured per child), then POV-Ray in parallel.
        nsc = [nsc_cpu(os.path.abspath(a.nsc), os.path.join(nsc_tree, r), a.include)
               for r in rel]
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
            pov = list(pool.map(lambda r: povray_parse(a.povray, os.path.join(pov_tree, r),
                                                       a.include), rel))
    both = [i for i in range(len(rel)) if nsc[i][0] and pov[i][0]]
    nsc_s = sum(nsc[i][1] for i in both)
    pov_s = sum(pov[i][1] for i in both)
    print("scenes both parse: %d of %d" % (len(both), len(rel)))
    print("nsc check CPU (whole process): %.2f s" % nsc_s)
    print("POV-Ray parse time (its statistics): %.2f s" % pov_s)
    print("ratio nsc / POV-Ray: %.3f" % (nsc_s / pov_s if pov_s else float("nan")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
