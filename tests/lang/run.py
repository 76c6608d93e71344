#!/usr/bin/env python3
"""Runs every tests/lang/<feature>/*.nsc and checks the expectations written in its comments.

  // expect: TEXT         one line of #debug output, in order (all of stderr's debug lines)
  // error: L:C: TEXT     a diagnostic "FILE:L:C: error: ...TEXT..." must appear
  // warning: TEXT        a warning containing TEXT must appear
  // no-warning: TEXT     no warning containing TEXT may appear
  // exit: N              expected exit status (default 0, or 65 when an error is expected)
  // args: ...            extra command-line arguments (e.g. -D NAME=VALUE)
  // only: nsc            run with --nsc only (the scene asks the renderer: min_extent(), trace())

Usage: run.py (--check PATH_TO_nsc_lang_check | --nsc PATH_TO_nsc) TESTS_DIR
Debug output and diagnostics both come on stderr; lines that are diagnostics (file:line:col:
..., their quoted source and caret lines, notes, POV-style warnings) are separated out before
the #debug lines are compared.
"""
import os
import re
import shlex
import subprocess
import sys

DIAG = re.compile(r"^(\S+):(\d+):(\d+): (error|warning|note): (.*)$")


def run_one(cmd, path, lang_only=False):
    text = open(path, encoding="utf-8", errors="replace").read()
    if lang_only and re.search(r"//\s*only:\s*nsc\b", text):
        return []
    expects, errors, warnings, exit_code, args = [], [], [], None, []
    absent = []
    for line in text.splitlines():
        m = re.search(r"//\s*expect:\s?(.*)$", line)
        if m:
            expects.append(m.group(1).rstrip())
        m = re.search(r"//\s*error:\s*(\d+):(\d+):\s*(.*)$", line)
        if m:
            errors.append((int(m.group(1)), int(m.group(2)), m.group(3).strip()))
        m = re.search(r"//\s*warning:\s*(.*)$", line)
        if m and not re.search(r"//\s*no-warning:", line):
            warnings.append(m.group(1).strip())
        m = re.search(r"//\s*no-warning:\s*(.*)$", line)
        if m:
            absent.append(m.group(1).strip())
        m = re.search(r"//\s*exit:\s*(\d+)", line)
        if m:
            exit_code = int(m.group(1))
        m = re.search(r"//\s*args:\s*(.*)$", line)
        if m:
            args += shlex.split(m.group(1))
    errors_allowed = bool(errors) or (exit_code is not None and exit_code != 0)
    if exit_code is None:
        exit_code = 65 if errors else 0
    try:
        p = subprocess.run(cmd + [path] + args, capture_output=True, timeout=60,
                           cwd=os.path.dirname(path))
    except subprocess.TimeoutExpired:
        return ["timed out (hang?)"]
    err = p.stderr.decode("utf-8", errors="replace")
    problems = []
    if p.returncode != exit_code:
        problems.append("exit %d, expected %d" % (p.returncode, exit_code))
    debug, diags = [], []
    lines = err.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    i = 0
    while i < len(lines):
        m = DIAG.match(lines[i])
        if m:
            diags.append(m)
            # quoted source line and caret line follow errors and warnings
            if m.group(4) != "note" and i + 2 < len(lines) + 1 and i + 1 < len(lines) \
                    and lines[i + 1].startswith("  "):
                i += 2
            i += 1
            continue
        if lines[i].startswith("File '") and "Parse Warning:" in lines[i]:
            diags.append(None)
            warnings_text = lines[i]
            i += 1
            continue
        debug.append(lines[i].rstrip())
        i += 1
    if expects != debug:
        problems.append("debug output differs:\n    expected %r\n    got      %r" % (expects, debug))
    for (l, c, msg) in errors:
        if not any(d and d.group(4) == "error" and int(d.group(2)) == l and int(d.group(3)) == c
                   and msg in d.group(5) for d in diags):
            problems.append("missing error %d:%d: %s" % (l, c, msg))
    for w in warnings:
        if w not in err:
            problems.append("missing warning containing %r" % w)
    for w in absent:
        if any(d and d.group(4) == "warning" and w in d.group(5) for d in diags):
            problems.append("unexpected warning containing %r" % w)
    if not errors_allowed and any(d and d.group(4) == "error" for d in diags):
        problems.append("unexpected error: " + next(d.group(0) for d in diags if d and d.group(4) == "error"))
    if problems:
        problems.append("stderr was:\n" + "\n".join("    | " + x for x in err.split("\n")))
    return problems


def main():
    if len(sys.argv) != 4 or sys.argv[1] not in ("--check", "--nsc"):
        print(__doc__)
        return 2
    sys.argv[2] = os.path.abspath(sys.argv[2])
    if not os.access(sys.argv[2], os.X_OK):
        print("binary not found or not executable: %s (build it first)" % sys.argv[2])
        return 1
    cmd = [sys.argv[2]] if sys.argv[1] == "--check" else [sys.argv[2], "check"]
    root = sys.argv[3]
    files = []
    for d, _, names in os.walk(root):
        files += [os.path.join(d, n) for n in names if n.endswith(".nsc") and not n.startswith("_")]
    files.sort()
    failed = 0
    for f in files:
        problems = run_one(cmd, os.path.abspath(f), sys.argv[1] == "--check")
        rel = os.path.relpath(f, root)
        if problems:
            failed += 1
            print("FAIL %s\n  %s" % (rel, "\n  ".join(problems)))
    print("%d tests, %d failed" % (len(files), failed))
    return 1 if failed or not files else 0


if __name__ == "__main__":
    sys.exit(main())
