#!/usr/bin/env python3
"""The POV-Ray example corpus, render stage: every installed example scene rendered by
`povray` and by `nsc render` at the same small size, and the two images compared.

  render_corpus.py --nsc NSC [--povray povray] [--examples DIR] [--include DIR]
                   [--width 160 --height 120] [--jobs N] [--timeout S] [--report FILE]
                   [--only SUBSTRING] [--keep DIR] [--antialias [LIST]]

Both programs see the scene as a user would run it from its folder: its `.ini` of the same
name when there is one (for the frame settings; POV-Ray reads it, nsc gets its first frame
number), no anti-aliasing, the same width and height. A pixel matches when every channel is
within 4/255. A scene matches when 99 % of its pixels do. The report (between the
<!-- corpus:render begin/end --> markers of docs/compatibility.md) gives per folder the scenes
both programs rendered, their mean fraction of matching pixels and the scenes that match,
and per scene the figures and, for a scene nsc does not draw, why (its first error, or the
first of its warnings about what it ignores).

With --antialias, only the scenes listed in LIST (tests/corpus/antialias_scenes.txt by
default; one path below the examples a line) are rendered, both programs with POV-Ray's
anti-aliasing switches `+A0.3` (method 1, depth 3, jitter on), and the report goes between the
<!-- corpus:antialias begin/end --> markers. POV-Ray's jitter is not nsc's, so beside the
fraction of matching pixels the report gives the mean channel difference.

This takes tens of minutes (POV-Ray's radiosity and media scenes are slow), so it is a make
target (`make corpus-render`), not part of `make test`. Exit 77 without povray or the examples.
"""
import argparse
import collections
import concurrent.futures
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import threading
import time
import zlib

DEFAULT_EXAMPLES = "/usr/share/doc/povray/examples"
DEFAULT_INCLUDE = "/usr/share/povray-3.7/include"
TOLERANCE = 4  # of 255, per channel
MATCH = 0.99   # of the pixels, for a scene to match
ANTIALIAS = ["+A0.3"]  # POV-Ray's switches for the anti-aliasing scenes, given to both
ANTIALIAS_LIST = os.path.join(os.path.dirname(os.path.abspath(__file__)), "antialias_scenes.txt")


def read_png(path):
    """(width, height, rows of (r, g, b) bytes) of an 8- or 16-bit RGB(A) or grey PNG."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if interlace:
        raise ValueError("interlaced PNG")
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[colour]
    bpp = channels * depth // 8
    stride = width * bpp
    raw = zlib.decompress(idat)
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        prev = line
        step = depth // 8
        pixels = []
        for x in range(width):
            px = line[x * bpp:(x + 1) * bpp:step]  # the high byte of 16-bit samples
            pixels.append((px[0], px[0], px[0]) if channels <= 2 else tuple(px[:3]))
        rows.append(pixels)
    return width, height, rows


def matching_fraction(a, b):
    (wa, ha, ra), (wb, hb, rb) = a, b
    if (wa, ha) != (wb, hb):
        return 0.0
    good = sum(1 for y in range(ha) for p, q in zip(ra[y], rb[y])
               if all(abs(u - v) <= TOLERANCE for u, v in zip(p, q)))
    return good / float(wa * ha)


def mean_difference(a, b, block=1):
    """The mean absolute channel difference of the images' block x block means, in 1/255 (255
    for images of different sizes). With blocks of 4 the noise of two jitters averages out
    where a pixel-by-pixel figure keeps it."""
    (wa, ha, ra), (wb, hb, rb) = a, b
    if (wa, ha) != (wb, hb):
        return 255.0
    total = count = 0
    for y0 in range(0, ha - block + 1, block):
        for x0 in range(0, wa - block + 1, block):
            sa = sb = None
            for y in range(y0, y0 + block):
                for p, q in zip(ra[y][x0:x0 + block], rb[y][x0:x0 + block]):
                    sa = list(p) if sa is None else [u + v for u, v in zip(sa, p)]
                    sb = list(q) if sb is None else [u + v for u, v in zip(sb, q)]
            total += sum(abs(u - v) for u, v in zip(sa, sb)) / float(block * block)
            count += len(sa)
    return total / float(max(1, count))


def write_antialias_report(path, results, a):
    both = [r for r in results if r["fraction"] is not None]
    out = ["## POV-Ray's example scenes with anti-aliasing\n",
           "`tests/corpus/render_corpus.py --antialias` renders the scenes of "
           "tests/corpus/antialias_scenes.txt at %dx%d with `%s` in both programs (method 1, "
           "depth 3, jitter on: docs/antialiasing.md). POV-Ray's jitter is not nsc's, so the "
           "pixels of supersampled edges differ by noise: the mean channel difference says how "
           "much, and that of the images' 4x4 block means (where the noise averages out) "
           "whether the two agree on average. **%d of %d scenes within 2/255 on the block "
           "means; %d of them also match %d %% of their pixels within %d/255.**\n"
           % (a.width, a.height, " ".join(a.extra), sum(r["block_mean"] <= 2 for r in both),
              len(results), sum(r["block_mean"] <= 2 and r["fraction"] >= MATCH for r in both),
              MATCH * 100, TOLERANCE),
           "| scene | matching pixels | mean difference | of 4x4 means | povray CPU s | "
           "nsc CPU s |",
           "|---|---|---|---|---|---|"]
    for r in sorted(results, key=lambda r: r["scene"]):
        if r["fraction"] is None:
            out.append("| `%s` | %s | - | - | - | - |" % (r["scene"], "povray failed" if not
                                                     r["pov_ok"] else "nsc failed: " + r["why"]))
            continue
        out.append("| `%s` | %.1f %% | %.2f/255 | %.2f/255 | %s | %s |"
                   % (r["scene"], 100 * r["fraction"], r["mean"], r["block_mean"],
                      seconds(r.get("pov_cpu")), seconds(r.get("nsc_cpu"))))
    write_section(path, "antialias", "\n".join(out) + "\n")


def write_section(path, name, section):
    """Puts `section` between the report's <!-- corpus:NAME begin/end --> marks (appended with
    them when the file has none)."""
    begin, end = "<!-- corpus:%s begin -->\n" % name, "<!-- corpus:%s end -->\n" % name
    text = open(path).read() if os.path.exists(path) else ""
    if begin in text and end in text:
        text = text[:text.index(begin) + len(begin)] + section + text[text.index(end):]
    else:
        text = text + "\n" + begin + section + end
    with open(path, "w") as f:
        f.write(text)
    print("wrote %s" % path)


def ini_frame(ini):
    """The first frame an INI file asks for (Initial_Frame / +KFI / Subset_Start_Frame)."""
    first = None
    for line in open(ini, errors="replace"):
        line = line.split(";")[0].strip()
        m = re.match(r"(?i)(initial_frame|subset_start_frame)\s*=\s*(-?\d+)", line) or \
            re.match(r"(?i)\+(kfi|sf)(-?\d+)$", line)
        if m:
            first = int(m.group(2))
    return first


def run(cmd, cwd, timeout):
    """(exit code or None on timeout, output, wall seconds, CPU seconds). The CPU time is the
    child's own (user + system, from wait4), so scenes rendered side by side do not count in
    each other's figures."""
    t0 = time.time()
    p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         stdin=subprocess.DEVNULL, env=dict(os.environ, HOME=cwd))
    timer = threading.Timer(timeout, p.kill)
    timer.start()
    out = p.stdout.read()
    _, status, usage = os.wait4(p.pid, 0)
    timed_out = not timer.is_alive()
    timer.cancel()
    p.returncode = os.waitstatus_to_exitcode(status)  # reaped here: Popen must not wait again
    p.stdout.close()
    wall, cpu = time.time() - t0, usage.ru_utime + usage.ru_stime
    if timed_out:
        return None, "timed out after %d s" % timeout, wall, cpu
    return p.returncode, out.decode("utf-8", "replace"), wall, cpu


def render_one(a, examples, scene, nsc_examples):
    folder = os.path.dirname(scene)
    # nsc runs in a copy of its own: POV-Ray's data files (#fopen ... write) are not nsc's to
    # overwrite, and nsc never clobbers a file it did not create.
    nsc_scene = os.path.join(nsc_examples, os.path.relpath(scene, examples))
    nsc_folder = os.path.dirname(nsc_scene)
    nsc_ini = os.path.splitext(nsc_scene)[0] + ".ini"
    base = os.path.splitext(os.path.basename(scene))[0]
    ini = os.path.join(folder, base + ".ini")
    frame = ini_frame(ini) if os.path.exists(ini) else None
    with tempfile.TemporaryDirectory(prefix="nsc-render-") as work:
        pov_png, nsc_png = os.path.join(work, "povray.png"), os.path.join(work, "nsc.png")
        pov = [a.povray] + ([ini] if os.path.exists(ini) else []) + [
            "+I" + scene, "+O" + pov_png, "+L" + folder, "+L" + a.include, "+W%d" % a.width,
            "+H%d" % a.height, "-A", "+FN8", "-D", "-V", "-GR", "-GS", "+WT1"] + a.extra
        if frame is not None:  # one frame of an animation
            pov += ["+SF%d" % frame, "+EF%d" % frame]
        code, text, pov_s, pov_cpu = run(pov, folder, a.timeout)
        # POV-Ray numbers an animation's frames: pick the one it wrote.
        written = [f for f in os.listdir(work) if f.startswith("povray") and f.endswith(".png")]
        pov_ok = code == 0 and bool(written)
        pov_why = "" if pov_ok else (text.strip().splitlines() or ["exit %s" % code])[-1][:100]
        if written:
            pov_png = os.path.join(work, sorted(written)[0])
        nsc = [a.nsc, "render", nsc_scene] + ([nsc_ini] if os.path.exists(nsc_ini) else []) + [
            "-o", nsc_png, "-I", nsc_folder, "-I", a.include, "--width", str(a.width),
            "--height", str(a.height), "--threads", "1", "--quiet"]
        # Without --antialias both programs get -A, which also turns off a scene INI's
        # Antialias=On (nsc refuses --spp beside the anti-aliasing an INI asks for).
        nsc += a.extra if a.extra else ["-A"]
        if frame is not None:  # one frame of an animation, as POV-Ray's +SF +EF above
            nsc += ["--frame", str(frame)]
        code, text, nsc_s, nsc_cpu = run(nsc, work, a.timeout)
        # An animation's frame is numbered (nsc01.png), as POV-Ray numbers its own.
        numbered = sorted(f for f in os.listdir(work) if f.startswith("nsc") and f.endswith(".png"))
        if numbered:
            nsc_png = os.path.join(work, numbered[0])
        errors = [l for l in text.splitlines() if ": error: " in l]
        warnings = [l for l in text.splitlines() if ": warning: " in l and "never used" not in l]
        nsc_ok = code == 0 and os.path.exists(nsc_png)
        nsc_why = (errors[0] if errors else
                   (text.strip().splitlines() or [""])[-1] if not nsc_ok else
                   warnings[0] if warnings else "")
        nsc_why = re.sub(r"^.*?: (error|warning): ", "", nsc_why)[:110]
        fraction = mean = block_mean = None
        if pov_ok and nsc_ok:
            try:
                fraction = matching_fraction(read_png(pov_png), read_png(nsc_png))
                mean = mean_difference(read_png(pov_png), read_png(nsc_png))
                block_mean = mean_difference(read_png(pov_png), read_png(nsc_png), 4)
            except (ValueError, KeyError, zlib.error) as e:
                nsc_why = "image not compared: %s" % e
        if a.keep and pov_ok and nsc_ok:
            stem = os.path.relpath(scene, examples).replace(os.sep, "__")[:-4]
            shutil.copyfile(pov_png, os.path.join(a.keep, stem + ".povray.png"))
            shutil.copyfile(nsc_png, os.path.join(a.keep, stem + ".nsc.png"))
    return dict(scene=os.path.relpath(scene, examples), pov_ok=pov_ok, pov_why=pov_why,
                nsc_ok=nsc_ok, why=nsc_why, fraction=fraction, mean=mean,
                block_mean=block_mean, warnings=len(warnings),
                pov_s=pov_s, nsc_s=nsc_s, pov_cpu=pov_cpu, nsc_cpu=nsc_cpu)


def seconds(s):
    return "-" if s is None else "%.2f" % s


def cost_summary(matched):
    """The render cost of the scenes both programs draw alike: nsc's CPU time over POV-Ray's,
    each measured for its own process in the same run (one thread each)."""
    timed = [r for r in matched if r.get("pov_cpu") and r.get("nsc_cpu") is not None]
    if not timed:
        return "CPU time was not measured in this run.\n"
    ratios = sorted(r["nsc_cpu"] / r["pov_cpu"] for r in timed)
    textured = sorted(r["nsc_cpu"] / r["pov_cpu"] for r in timed
                      if r["scene"].startswith("textures" + os.sep))
    median = lambda xs: (xs[(len(xs) - 1) // 2] + xs[len(xs) // 2]) / 2
    line = ("**Cost**: over the %d scenes that match, nsc's CPU time is a median %.2f× POV-Ray's "
            "(each a single-threaded process, user + system time, parsing included; nsc is "
            "faster on %d of them)" % (len(timed), median(ratios),
                                       sum(1 for x in ratios if x < 1)))
    if textured:
        line += "; over the %d of them in `textures/`, a median %.2f×" % (len(textured),
                                                                          median(textured))
    return line + ".\n"


def write_report(path, results, a):
    folders = collections.defaultdict(list)
    for r in results:
        folders[r["scene"].split(os.sep)[0]].append(r)
    both = [r for r in results if r["fraction"] is not None]
    matched = [r for r in both if r["fraction"] >= MATCH]
    out = ["## Rendering POV-Ray's example scenes\n",
           "`make corpus-render` (tests/corpus/render_corpus.py): each scene rendered by `povray` "
           "and by `nsc render` at %dx%d without anti-aliasing (the first frame of an animation, "
           "from the scene's `.ini`), compared pixel by pixel: a pixel matches when every channel "
           "is within %d/255, a scene when %d %% of its pixels do.\n"
           % (a.width, a.height, TOLERANCE, MATCH * 100),
           "**%d of %d scenes rendered by both programs; %d of them match.** POV-Ray itself "
           "rendered %d; nsc %d.\n" % (len(both), len(results), len(matched),
                                        sum(r["pov_ok"] for r in results),
                                        sum(r["nsc_ok"] for r in results)),
           cost_summary(matched),
           "| folder | scenes | both rendered | mean matching pixels | scenes that match |",
           "|---|---|---|---|---|"]
    for top in sorted(folders):
        rs = folders[top]
        fs = [r["fraction"] for r in rs if r["fraction"] is not None]
        mean = "%.1f %%" % (100 * sum(fs) / len(fs)) if fs else "-"
        out.append("| `%s` | %d | %d | %s | %d |" % (top, len(rs), len(fs), mean,
                                                   sum(1 for f in fs if f >= MATCH)))
    out += ["\n<details><summary>Per scene: matching pixels, and why nsc differs</summary>\n",
            "| scene | matching pixels | povray CPU s | nsc CPU s | what nsc does not draw (first) |",
            "|---|---|---|---|---|"]
    for r in sorted(results, key=lambda r: r["scene"]):
        f = ("%.1f %%" % (100 * r["fraction"])) if r["fraction"] is not None else \
            ("povray failed: " + r["pov_why"] if not r["pov_ok"] else "nsc failed")
        why = r["why"].replace("|", "\\|")
        out.append("| `%s` | %s | %s | %s | %s |" % (r["scene"], f.replace("|", "\\|"),
                                                  seconds(r.get("pov_cpu")),
                                                  seconds(r.get("nsc_cpu")), why))
    out.append("\n</details>\n")
    write_section(path, "render", "\n".join(out) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nsc", required=True)
    ap.add_argument("--povray", default=shutil.which("povray"))
    ap.add_argument("--examples", default=DEFAULT_EXAMPLES)
    ap.add_argument("--include", default=DEFAULT_INCLUDE)
    ap.add_argument("--width", type=int, default=160)
    ap.add_argument("--height", type=int, default=120)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--timeout", type=int, default=120)
    ap.add_argument("--report")
    ap.add_argument("--only", default="")
    ap.add_argument("--keep")
    ap.add_argument("--results", help="JSON of every scene's figures: written after a run, "
                    "or with --report-only read to rewrite the report without rendering")
    ap.add_argument("--report-only", action="store_true")
    ap.add_argument("--antialias", nargs="?", const=ANTIALIAS_LIST, metavar="LIST",
                    help="render only LIST's scenes, with %s" % " ".join(ANTIALIAS))
    ap.add_argument("--switches", default=" ".join(ANTIALIAS),
                    help="with --antialias, the switches both programs get instead of %s (for "
                    "example '+A0.3 -J', without jitter, which can match pixel for pixel)"
                    % " ".join(ANTIALIAS))
    a = ap.parse_args()
    a.extra = a.switches.split() if a.antialias else []
    listed = None
    if a.antialias:
        listed = set(l.split("#")[0].strip() for l in open(a.antialias)) - {""}
    report = write_antialias_report if a.antialias else write_report
    if a.report_only:
        results = json.load(open(a.results))
        report(a.report, results, a)
        return 0
    if not a.povray or not os.path.isdir(a.examples):
        print("SKIPPED: POV-Ray 3.7 or its examples are not installed (Debian: povray, "
              "povray-examples)")
        return 77
    a.nsc = os.path.abspath(a.nsc)
    if a.keep:
        os.makedirs(a.keep, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="nsc-corpus-") as work:
        # Scenes write data files beside themselves: they run in a copy of the examples.
        examples = os.path.join(work, "examples")
        nsc_examples = os.path.join(work, "examples-nsc")
        shutil.copytree(a.examples, examples, symlinks=True)
        shutil.copytree(a.examples, nsc_examples, symlinks=True)
        scenes = sorted(os.path.join(d, f) for d, _, files in os.walk(examples)
                        for f in files if f.endswith(".pov") and a.only in os.path.join(d, f)
                        and (listed is None or
                             os.path.relpath(os.path.join(d, f), examples) in listed))
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
            results = list(pool.map(lambda s: render_one(a, examples, s, nsc_examples), scenes))
    for r in results:
        f = "%.1f%%" % (100 * r["fraction"]) if r["fraction"] is not None else "-"
        m = (" mean %.2f/255, of 4x4 means %.2f/255" % (r["mean"], r["block_mean"])
             if a.antialias and r.get("mean") is not None else "")
        print("%-60s %7s%s %s" % (r["scene"], f, m, r["why"][:60]))
    both = [r for r in results if r["fraction"] is not None]
    print("corpus: %d of %d scenes rendered by both, %d match"
          % (len(both), len(results), sum(r["fraction"] >= MATCH for r in both)))
    if a.results:
        with open(a.results, "w") as f:
            json.dump(results, f, indent=1)
    if a.report:
        report(a.report, results, a)
    return 0


if __name__ == "__main__":
    sys.exit(main())
