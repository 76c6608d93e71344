#!/usr/bin/env python3
"""Shadow-ray seed maps change no pixel: every example (and stability case) rendered with
`--secondary-method seedmap` (the light maps answer shadow rays) must equal the render with
`--secondary-method clip` byte for byte, and the light maps must have answered some rays.

usage: shadow_map_equality.py NSC ROOT [--keep DIR] [--only SUBSTRING]
"""
import argparse
import json
import os
import shlex
import subprocess
import sys
import tempfile


def cases(root):
    """(name, scene path, extra options) of the examples (nsc-test.txt) and stability cases."""
    out = []
    with open(os.path.join(root, "examples", "nsc-test.txt")) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            words = shlex.split(line)
            out.append((words[0], os.path.join(root, "examples", words[0]), words[1:]))
    stab = os.path.join(root, "tests", "stability")
    for name in sorted(os.listdir(stab)):
        if name.endswith(".nsc"):
            out.append(("stability/" + name, os.path.join(stab, name),
                        ["--width", "160", "--height", "120"]))
    # POV-Ray scenes on its teapot.inc, when POV-Ray's examples and includes are installed.
    teapot, include = "/usr/share/doc/povray/examples/advanced/teapot", "/usr/share/povray-3.7/include"
    here = os.path.dirname(os.path.abspath(__file__))
    for name in sorted(os.listdir(here)):
        if name.endswith(".pov"):
            if os.path.isdir(teapot) and os.path.isdir(include):
                out.append(("lightmap/" + name, os.path.join(here, name),
                            ["--width", "320", "--height", "240", "-I", teapot, "-I", include]))
            else:
                print("%s: skipped (POV-Ray's teapot example or includes not installed)" % name)
    return out


def render(nsc, root, scene, options, method, out_png, stats):
    # nsc's stdlib for its own scenes only: it has a teapot.inc of its own.
    includes = [] if scene.endswith(".pov") else ["-I", os.path.join(root, "stdlib")]
    cmd = [nsc, "render", scene, "-o", out_png, "--quiet", "--secondary-method", method,
           "--stats", stats] + includes + ["-I", os.path.dirname(scene)] + options
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError("failed: %s\n%s" % (" ".join(cmd), r.stderr[-2000:]))
    with open(stats) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("nsc")
    ap.add_argument("root")
    ap.add_argument("--keep")
    ap.add_argument("--only")
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="nsc-lightmap-")
    os.makedirs(work, exist_ok=True)
    failures, answered = 0, 0
    for name, scene, options in cases(a.root):
        if a.only and a.only not in name:
            continue
        tag = name.replace("/", "_").replace(".nsc", "").replace(".pov", "")
        pngs, counters = {}, {}
        for method in ("seedmap", "clip"):
            png = os.path.join(work, "%s.%s.png" % (tag, method))
            stats = render(a.nsc, a.root, scene, options, method, png,
                           os.path.join(work, "%s.%s.json" % (tag, method)))
            with open(png, "rb") as f:
                pngs[method] = f.read()
            counters[method] = stats.get("counters", {})
        c = counters["seedmap"]
        rays, hits = c.get("lightmap.rays", 0), c.get("lightmap.hits", 0)
        same = pngs["seedmap"] == pngs["clip"]
        answered += hits
        print("%-40s %s  lightmap rays %7d hits %6d clear_proved %7d fallbacks %7d"
              " (narrowed %7d, start_only %6d)" %
              (name, "same" if same else "DIFFERENT", rays, hits,
               c.get("lightmap.clear_proved", 0), c.get("lightmap.fallbacks", 0),
               c.get("lightmap.narrowed", 0), c.get("lightmap.start_only", 0)))
        failures += not same
    if failures:
        print("%d scene(s) differ (images kept in %s)" % (failures, work))
        return 1
    if not a.only and answered == 0:
        print("the light maps answered no shadow ray: the test tested nothing")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
