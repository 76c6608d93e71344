#!/usr/bin/env python3
"""The POV-Ray example corpus, parse stage: `nsc check` on every installed example scene.

  check_corpus.py --nsc NSC [--examples DIR] [--include DIR] [--expect FILE] [--update]
                  [--report FILE] [--jobs N]

Every scene is checked as a POV-Ray user would: `nsc check SCENE [SCENE.ini] -I SCENE_DIR
-I INCLUDE --width 160 --height 120`, with the scene's INI file of the same name when it has
one, at the render stage's image size.
A scene passes when nsc exits 0. The run fails (exit 1) when
  - a scene listed in the expectations file (the scenes that parsed before) no longer parses,
  - or nsc ends in anything but 0 or 65 (a crash, a signal, a hang past the timeout).
--update rewrites the expectations file with the scenes that pass now. --report writes the
Markdown summary (per folder, and the first errors by cause) into FILE, between its
<!-- corpus:parse begin/end --> markers when it has them (docs/compatibility.md does).
Exit 77 (ctest: Skipped) when the examples are not installed (Debian: povray-examples).
"""
import argparse
import collections
import concurrent.futures
import os
import re
import shutil
import subprocess
import tempfile
import sys

DEFAULT_EXAMPLES = "/usr/share/doc/povray/examples"
DEFAULT_INCLUDE = "/usr/share/povray-3.7/include"
TIMEOUT_S = 30


def check_one(nsc, scene, include):
    # At 160x120, as the render stage renders: some scenes build what the image size asks for
    # (the mesh_camera demos a mesh of one traced ray per pixel: 960,000 triangles at 800x600).
    cmd = [nsc, "check", scene, "-I", os.path.dirname(scene), "-I", include, "--width", "160",
           "--height", "120"]
    # A scene's .ini of the same name holds its frame settings (portfolio/*.pov index arrays
    # by frame_number): as a POV-Ray user runs it, nsc reads it too.
    ini = os.path.splitext(scene)[0] + ".ini"
    if os.path.exists(ini):
        cmd.insert(3, ini)
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return scene, None, "timed out after %d s" % TIMEOUT_S, 0
    lines = p.stderr.splitlines()
    first_error = next((l for l in lines if ": error: " in l), "")
    # What the scene uses that nsc reads but does not draw: each warning's text (not its place)
    # once per scene. A scene's own #warning messages and unused identifiers are not that.
    warnings = sorted({re.sub(r"^.*?: warning: ", "", l) for l in lines
                       if ": warning: " in l and "declared but never used" not in l})
    return scene, p.returncode, first_error, warnings


def cause_of(error_line):
    """The first error without its place and particulars: a key for counting causes."""
    m = re.search(r": error: (.*)$", error_line)
    text = m.group(1) if m else error_line
    text = re.sub(r"'[^'\s]{25,}'", "'…'", text)  # short names stay: they say what is missing
    text = re.sub(r"\"[^\"]*\"", "\"…\"", text)
    text = re.sub(r"\b\d+:\d+\b", "L:C", text)
    return text[:110]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nsc", required=True)
    ap.add_argument("--examples", default=DEFAULT_EXAMPLES)
    ap.add_argument("--include", default=DEFAULT_INCLUDE)
    ap.add_argument("--expect")
    ap.add_argument("--update", action="store_true")
    ap.add_argument("--report")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    a = ap.parse_args()
    if not os.path.isdir(a.examples) or not os.path.isdir(a.include):
        print("SKIPPED: POV-Ray's examples or include files are not installed "
              "(Debian: povray-examples, povray-includes)")
        return 77
    # Scenes write data files (#fopen ... write) beside themselves: they run in a copy of the
    # examples, so the installed ones stay as Debian installed them (and a later run finds no
    # file it did not create).
    with tempfile.TemporaryDirectory(prefix="nsc-corpus-") as work:
        examples = os.path.join(work, "examples")
        shutil.copytree(a.examples, examples, symlinks=True)
        scenes = sorted(os.path.join(d, f) for d, _, files in os.walk(examples)
                        for f in files if f.endswith(".pov"))
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
            results = list(pool.map(lambda s: check_one(a.nsc, s, a.include), scenes))

    rel = lambda s: os.path.relpath(s, examples)
    passed = {rel(s) for s, code, _, _ in results if code == 0}
    broken = [(rel(s), code, err) for s, code, err, _ in results if code not in (0, 65)]
    print("corpus: %d of %d example scenes parse" % (len(passed), len(results)))
    status = 0
    for s, code, err in broken:
        print("BROKEN: %s: exit %s %s" % (s, code, err))
        status = 1
    if a.expect and not a.update:
        expected = set()
        if os.path.exists(a.expect):
            expected = {l.strip() for l in open(a.expect) if l.strip() and not l.startswith("#")}
        lost = sorted(expected - passed)
        gained = sorted(passed - expected)
        for s in lost:
            err = next(e for x, c, e, _ in results if rel(x) == s)
            print("REGRESSION: %s no longer parses: %s" % (s, err))
            status = 1
        if gained:
            print("%d scenes parse that the expectations do not list (run with --update): %s"
                  % (len(gained), ", ".join(gained[:10]) + (" …" if len(gained) > 10 else "")))
    if a.expect and a.update:
        with open(a.expect, "w") as f:
            f.write("# Example scenes (under %s) that `nsc check` parses; tests/corpus/"
                    "check_corpus.py --update rewrites this list.\n" % DEFAULT_EXAMPLES)
            for s in sorted(passed):
                f.write(s + "\n")
        print("wrote %s (%d scenes)" % (a.expect, len(passed)))
    if a.report:
        write_report(a.report, results, rel)
    return status


def write_report(path, results, rel):
    folders = collections.defaultdict(lambda: [0, 0, 0])  # parse, total, warnings of passing
    causes = collections.Counter()
    features = collections.Counter()
    for s, code, err, warnings in results:
        if code == 0:
            features.update(warnings)
        top = rel(s).split(os.sep)[0]
        folders[top][1] += 1
        if code == 0:
            folders[top][0] += 1
            folders[top][2] += len(warnings)
        else:
            causes[cause_of(err)] += 1
    total = len(results)
    ok = sum(1 for _, c, _, _ in results if c == 0)
    clean = sum(1 for _, c, _, w in results if c == 0 and not w)
    out = []
    out.append("## Parsing POV-Ray's example scenes\n")
    out.append("`nsc check SCENE [SCENE.ini] -I SCENE_DIR -I /usr/share/povray-3.7/include --width 160 --height 120` on the %d scenes "
               "Debian's `povray-examples` installs (`make corpus`, tests/corpus/check_corpus.py; "
               "the ctest `corpus.parse` fails when a scene that parsed no longer does).\n" % total)
    out.append("**%d of %d parse** (%d of them without a warning about an ignored construct).\n"
               % (ok, total, clean))
    out.append("| folder | parse | scenes | warnings (distinct per scene) in the scenes that parse |")
    out.append("|---|---|---|---|")
    for top in sorted(folders):
        p, t, w = folders[top]
        out.append("| `%s` | %d | %d | %d |" % (top, p, t, w))
    out.append("\nWhat the scenes that parse use and nsc reads but does not draw yet, by the number "
               "of scenes that warn of it (the 30 most common; issues 18 and 19 draw them):\n")
    out.append("| scenes | warning |")
    out.append("|---|---|")
    for text, n in features.most_common(30):
        out.append("| %d | %s |" % (n, text.replace("|", "\\|")))
    out.append("\nThe first error of the scenes that do not parse, by cause:\n")
    out.append("| scenes | first error |")
    out.append("|---|---|")
    ranked = causes.most_common()
    for cause, n in ranked[:40]:
        out.append("| %d | %s |" % (n, cause.replace("|", "\\|")))
    if len(ranked) > 40:
        out.append("| %d | (%d other first errors) |" % (sum(n for _, n in ranked[40:]),
                                                     len(ranked) - 40))
    section = "\n".join(out) + "\n"
    begin, end = "<!-- corpus:parse begin -->\n", "<!-- corpus:parse end -->\n"
    text = open(path).read() if os.path.exists(path) else ""
    if begin in text and end in text:  # the generated section of a page with prose around it
        text = text[:text.index(begin) + len(begin)] + section + text[text.index(end):]
    else:
        text = begin + section + end
    with open(path, "w") as f:
        f.write(text)
    print("wrote %s" % path)


if __name__ == "__main__":
    sys.exit(main())
