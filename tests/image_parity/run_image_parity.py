#!/usr/bin/env python3
"""Images against POV-Ray 3.7: every scene of this folder rendered by `povray` and by
`nsc render` at the same size without anti-aliasing, compared pixel by pixel.

  run_image_parity.py --nsc NSC [--povray povray] [--only SUBSTRING] [--keep DIR] [-j N]

A pixel matches when every channel is within 4/255, a scene when at least 99 % of its pixels
do: the target of the texture and shape issues, the same rule as the corpus harness
(tests/corpus/render_corpus.py, whose PNG reader this uses). A scene sets its size with a
comment `// size: W H` (160 x 120 when it has none). Each scene is one feature (a pattern, a
map, a normal, a finish, an atmosphere) so that a failure names what broke. POV-Ray is the
oracle, run live: without it the test is Skipped (exit 77). The image-map scenes read the
test images images/make_images.py writes into a temporary folder, which both programs search
(+L and -I) besides this folder.

A scene may carry options of its own in a comment `// options: +A0.3 +AM2 +R3 -J`: POV-Ray's
switches, given to both programs (nsc render reads POV-Ray's switches after its own words), so
the anti-aliasing scenes are rendered alike. Jittered anti-aliasing cannot match pixel for pixel
(POV-Ray's jitter table is not nsc's hash): those scenes live in statistical/ and are judged,
with --statistical, by their mean difference (at most 2/255 per channel), as the focal-blur
scene of the corpus is.
"""
import argparse
import concurrent.futures
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "corpus"))
from render_corpus import read_png, MATCH, TOLERANCE  # noqa: E402
sys.path.insert(0, os.path.join(HERE, "images"))
import make_images  # noqa: E402

INCLUDE = "/usr/share/povray-3.7/include"


MEAN_LIMIT = 2.0  # statistical scenes: mean channel difference, in 1/255


def options_of(scene):
    m = re.search(r"//\s*options:([^\n]*)", open(scene, errors="replace").read())
    return m.group(1).split() if m else []


def size_of(scene):
    m = re.search(r"//\s*size:\s*(\d+)\s+(\d+)", open(scene, errors="replace").read())
    return (int(m.group(1)), int(m.group(2))) if m else (160, 120)


def compare(a, b):
    """(fraction of matching pixels, largest channel difference, mean channel difference)."""
    (wa, ha, ra), (wb, hb, rb) = a, b
    if (wa, ha) != (wb, hb):
        return 0.0, 255, 255.0
    good, worst, total, channels = 0, 0, 0, 0
    for y in range(ha):
        for p, q in zip(ra[y], rb[y]):
            diffs = [abs(u - v) for u, v in zip(p, q)]
            d = max(diffs)
            worst = max(worst, d)
            good += d <= TOLERANCE
            total += sum(diffs)
            channels += len(diffs)
    return good / float(wa * ha), worst, total / float(max(1, channels))


def render(a, scene):
    w, h = size_of(scene)
    options = options_of(scene)
    name = os.path.basename(scene)
    with tempfile.TemporaryDirectory(prefix="nsc-image-parity-") as work:
        pov_png, nsc_png = os.path.join(work, "povray.png"), os.path.join(work, "nsc.png")
        pov = [a.povray, "+I" + scene, "+O" + pov_png, "+L" + HERE, "+L" + a.images, "+L" + INCLUDE,
               "+W%d" % w, "+H%d" % h, "-A", "+FN8", "-D", "-V", "-GR", "-GS", "+WT1"] + options
        # POV-Ray gives up when its render thread is slow to start on a loaded machine ("Timed
        # out waiting for worker thread startup"): that is the oracle failing to run, not an
        # answer, so it is asked again (twice at most).
        for attempt in range(3):
            p = subprocess.run(pov, cwd=work, capture_output=True, timeout=300,
                               stdin=subprocess.DEVNULL, env=dict(os.environ, HOME=work))
            if b"waiting for worker thread startup" not in p.stderr:
                break
        if p.returncode != 0 or not os.path.exists(pov_png):
            return name, None, None, "povray failed: " + p.stderr.decode(errors="replace")[-300:]
        nsc = [a.nsc, "render", scene, "-o", nsc_png, "-I", HERE, "-I", a.images, "-I", INCLUDE,
               "--width", str(w), "--height", str(h), "--quiet"]
        nsc += options if options else ["--spp", "1"]
        p = subprocess.run(nsc, cwd=work, capture_output=True, timeout=300,
                           stdin=subprocess.DEVNULL)
        if p.returncode != 0 or not os.path.exists(nsc_png):
            return name, None, None, "nsc failed: " + p.stderr.decode(errors="replace")[-300:]
        warnings = [l for l in p.stderr.decode(errors="replace").splitlines()
                    if ": warning: " in l]
        fraction, worst, mean = compare(read_png(pov_png), read_png(nsc_png))
        if a.keep:
            stem = os.path.join(a.keep, name[:-4])
            shutil.copyfile(pov_png, stem + ".povray.png")
            shutil.copyfile(nsc_png, stem + ".nsc.png")
        why = "largest difference %d/255, mean %.2f/255" % (worst, mean)
        if warnings:
            why += "; nsc warned: " + warnings[0]
        return name, fraction, mean, why


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nsc", required=True)
    ap.add_argument("--povray", default=shutil.which("povray"))
    ap.add_argument("--only", default="")
    ap.add_argument("--keep")
    ap.add_argument("-j", "--jobs", type=int, default=2)
    ap.add_argument("--statistical", action="store_true",
                    help="the scenes of statistical/, judged by their mean difference")
    a = ap.parse_args()
    if not a.povray or not os.path.isdir(INCLUDE):
        print("SKIPPED: POV-Ray 3.7 or its include files are not installed "
              "(Debian: povray, povray-includes)")
        return 77
    a.nsc = os.path.abspath(a.nsc)
    if a.keep:
        os.makedirs(a.keep, exist_ok=True)
    folder = os.path.join(HERE, "statistical") if a.statistical else HERE
    scenes = sorted(os.path.join(folder, f) for f in os.listdir(folder)
                    if f.endswith(".pov") and a.only in f)
    images = tempfile.TemporaryDirectory(prefix="nsc-image-parity-images-")
    a.images = images.name
    make_images.main(a.images)
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        results = list(pool.map(lambda s: render(a, s), scenes))
    images.cleanup()
    failed = 0
    for name, fraction, mean, why in results:
        if a.statistical:
            ok = mean is not None and mean <= MEAN_LIMIT
        else:
            ok = fraction is not None and fraction >= MATCH
        failed += not ok
        shown = "%.2f%%" % (100 * fraction) if fraction is not None else "-"
        print("%-4s %-40s %8s  %s" % ("ok" if ok else "FAIL", name, shown, why))
    if a.statistical:
        print("image parity: %d of %d statistical scenes match POV-Ray (mean difference "
              "<= %g/255)" % (len(results) - failed, len(results), MEAN_LIMIT))
    else:
        print("image parity: %d of %d scenes match POV-Ray (>= %d %% of pixels within %d/255)"
              % (len(results) - failed, len(results), MATCH * 100, TOLERANCE))
    return 1 if failed or not results else 0


if __name__ == "__main__":
    sys.exit(main())
