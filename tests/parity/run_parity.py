#!/usr/bin/env python3
"""Parity with POV-Ray 3.7: every tests/parity/*.pov script must print, through `nsc check`,
exactly the #debug text POV-Ray itself prints for it, byte for byte.

POV-Ray is the oracle and is run live: no expected output is stored, so a script can never
drift from what POV-Ray really does. POV-Ray's debug stream is captured with its own +GD file
(warnings, render and statistics streams off, no display, no image file); nsc's is its stderr
with the diagnostics blocks taken out (nsc prints #debug text and diagnostics to the same
stream).

    run_parity.py --nsc build/nsc [--povray povray] [-j N] [SCRIPT ...]

Prints a unified diff for every mismatch and ends with `N passed, N failed`.
"""

import argparse
import concurrent.futures
import difflib
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
# Both programs see the same image size, so image_width/image_height can be compared too.
WIDTH, HEIGHT = 64, 48
POVRAY_INCLUDE = "/usr/share/povray-3.7/include"

# A diagnostic from nsc: `file:line:col: error|warning|note: message`, then (when it has a
# location) the quoted source line and the caret line, both indented by two spaces.
DIAG_HEAD = re.compile(r"^.*:\d+:\d+: (error|warning|note): ")
OTHER_DIAG = re.compile(r"^(note: |<command line>: |File '.*' line \d+: Parse Warning: )")


def find_povray(explicit):
    """The POV-Ray executable (ctest runs this through require.sh povray, which reports the test
    as skipped where POV-Ray is not installed)."""
    if explicit:
        return explicit
    found = shutil.which("povray")
    if not found:
        sys.exit("parity: POV-Ray 3.7 is needed as the oracle (Debian: povray)")
    return found


def povray_debug(povray, script):
    """(debug text, error) for one script, as POV-Ray 3.7 prints it."""
    # POV-Ray now and then exits 1 on a script it otherwise accepts, printing no error (seen
    # once in a fresh-machine run under load): a run that fails without a message is tried
    # again, twice at most, and a script it rejects with a message is rejected at once.
    for attempt in range(3):
        text, error, silent = povray_once(povray, script)
        if error is None or not silent:
            return text, error
    return text, error + " (3 tries)"


def povray_once(povray, script):
    """(debug text, error, the failure printed no error message) for one run of POV-Ray."""
    with tempfile.TemporaryDirectory(prefix="nsc-parity-") as work:
        env = dict(os.environ, HOME=work)  # no user povray.conf/ini from the caller's home
        cmd = [povray, "+I" + script, "+L" + os.path.dirname(script), "+GDdebug.txt",
               "-GR", "-GS", "-GW", "-GF", "-D", "-V", "-F", "+W%d" % WIDTH, "+H%d" % HEIGHT,
               "+WT1"]
        try:
            run = subprocess.run(cmd, cwd=work, env=env, stdin=subprocess.DEVNULL,
                                 capture_output=True, timeout=120)
        except subprocess.TimeoutExpired:
            return None, "POV-Ray timed out", False
        path = os.path.join(work, "debug.txt")
        text = open(path, "rb").read() if os.path.exists(path) else b""
        if run.returncode != 0:
            console = (run.stdout + run.stderr).replace(b"\r", b"\n").decode("utf-8", "replace")
            errors = [l for l in console.splitlines() if "rror" in l]
            tail = " | ".join(console.strip().splitlines()[-3:])
            return None, "POV-Ray rejected the script (exit %d): %s" % (
                run.returncode, " | ".join(errors[-4:]) or "no error printed; last lines: " + tail), \
                not errors
        return text, None, False


def strip_diagnostics(stderr):
    """nsc's stderr without its diagnostics: what remains is the #debug text."""
    lines = stderr.split(b"\n")
    out, skipped, i = [], [], 0
    while i < len(lines):
        line = lines[i].decode("utf-8", "replace")
        if DIAG_HEAD.match(line):
            skipped.append(line)
            i += 1
            # The quoted source line and the caret under it.
            if (i + 1 < len(lines) and lines[i].startswith(b"  ")
                    and lines[i + 1].strip().startswith(b"^")):
                i += 2
            continue
        if OTHER_DIAG.match(line):
            skipped.append(line)
            i += 1
            continue
        out.append(lines[i])
        i += 1
    return b"\n".join(out), skipped


def nsc_debug(nsc, script):
    """(debug text, error, diagnostics) for one script run through `nsc check`."""
    # As POV-Ray runs in a fresh folder, so does nsc: a script that writes files (#fopen)
    # writes them beside its copy there, never into the source tree; its includes are found
    # through -I.
    with tempfile.TemporaryDirectory(prefix="nsc-parity-") as work:
        copy = os.path.join(work, os.path.basename(script))
        shutil.copyfile(script, copy)
        cmd = [nsc, "check", copy, "-I", os.path.dirname(os.path.abspath(script)),
               "--width", str(WIDTH), "--height", str(HEIGHT)]
        if os.path.isdir(POVRAY_INCLUDE):  # POV-Ray's own library path (transforms.inc ...)
            cmd += ["-I", POVRAY_INCLUDE]
        try:
            run = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True, timeout=60)
        except subprocess.TimeoutExpired:
            return None, "nsc check timed out", []
    text, diags = strip_diagnostics(run.stderr)
    if run.returncode != 0:
        return text, "nsc check exited with %d" % run.returncode, diags
    return text, None, diags


def compare(nsc, povray, script):
    """(passed, report) for one script."""
    name = os.path.basename(script)
    expected, perr = povray_debug(povray, script)
    if perr:
        return False, "FAIL %s: %s\n" % (name, perr)
    actual, nerr, diags = nsc_debug(nsc, script)
    if nerr is None and actual == expected:
        return True, "ok   %s\n" % name
    report = ["FAIL %s%s\n" % (name, ": " + nerr if nerr else "")]
    for d in diags[:10]:
        report.append("  nsc: %s\n" % d)
    diff = difflib.unified_diff(
        expected.decode("utf-8", "replace").splitlines(keepends=True),
        (actual or b"").decode("utf-8", "replace").splitlines(keepends=True),
        fromfile="povray/" + name, tofile="nsc/" + name)
    for line in diff:
        report.append(line if line.endswith("\n") else line + "\n\\ no newline at end\n")
    return False, "".join(report)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nsc", required=True, help="the nsc executable")
    ap.add_argument("--povray", help="the POV-Ray 3.7 executable (default: povray on PATH)")
    ap.add_argument("-j", "--jobs", type=int, default=2)
    ap.add_argument("scripts", nargs="*", help="scripts to run (default: tests/parity/*.pov)")
    args = ap.parse_args()

    scripts = [os.path.abspath(s) for s in args.scripts] or sorted(
        os.path.join(HERE, f) for f in os.listdir(HERE) if f.endswith(".pov"))
    if not scripts:
        sys.exit("parity: no scripts")
    nsc = os.path.abspath(args.nsc)
    povray = find_povray(args.povray)

    passed = failed = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        for ok, report in pool.map(lambda s: compare(nsc, povray, s), scripts):
            sys.stdout.write(report)
            sys.stdout.flush()
            if ok:
                passed += 1
            else:
                failed += 1
    print("%d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
