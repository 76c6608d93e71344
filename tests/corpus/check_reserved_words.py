#!/usr/bin/env python3
"""Checks lang/syntax/reserved_words.cpp against POV-Ray 3.7 itself: every word in the table
must be one povray reserves (`#declare WORD = 1;` is a parse error), and no word POV-Ray's
include files and example scenes use may be reserved by povray and missing from the table.

  check_reserved_words.py [--povray povray] [--jobs N]

It starts povray once per word (some 3,500 candidates: several minutes on two cores), so it is
a make target (`make reserved-words`), not part of `make test`. Exit 77 when povray is missing.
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
ROOT = os.path.dirname(os.path.dirname(HERE))
TABLE = os.path.join(ROOT, "lang", "syntax", "reserved_words.cpp")
SOURCES = ["/usr/share/povray-3.7/include", "/usr/share/doc/povray/examples"]


def table_words():
    text = open(TABLE).read().split("kNotBlockWords")[0]
    return re.findall(r'"([a-z_0-9]+)"', text)


def reserved(povray, word):
    with tempfile.TemporaryDirectory(prefix="nsc-words-") as work:
        with open(os.path.join(work, "w.pov"), "w") as f:
            f.write("#version 3.7;\n#declare %s = 1;\n" % word)
        run = subprocess.run([povray, "+Iw.pov", "-D", "+W8", "+H8", "-GR", "-GS", "-GW"],
                             cwd=work, env=dict(os.environ, HOME=work), capture_output=True,
                             stdin=subprocess.DEVNULL, timeout=60)
        return b"Parse Error" in run.stdout + run.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--povray", default=shutil.which("povray"))
    ap.add_argument("--jobs", type=int, default=4)
    a = ap.parse_args()
    if not a.povray:
        print("SKIPPED: POV-Ray 3.7 is not installed (Debian: povray)")
        return 77
    words = table_words()
    used = set()
    for folder in SOURCES:
        for d, _, files in os.walk(folder):
            for name in files:
                if name.endswith((".pov", ".inc", ".mcr")):
                    text = open(os.path.join(d, name), errors="replace").read()
                    used.update(re.findall(r"\b[a-z][a-z0-9_]*\b", text))
    candidates = sorted(set(words) | used)
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        answers = dict(zip(candidates, pool.map(lambda w: reserved(a.povray, w), candidates)))
    not_reserved = [w for w in words if not answers[w]]
    missing = [w for w in sorted(used) if answers[w] and w not in words]
    for w in not_reserved:
        print("NOT RESERVED by povray but in the table: %s" % w)
    for w in missing:
        print("RESERVED by povray but missing from the table: %s" % w)
    print("%d words in the table, %d candidates checked, %d problems"
          % (len(words), len(candidates), len(not_reserved) + len(missing)))
    return 1 if not_reserved or missing else 0


if __name__ == "__main__":
    sys.exit(main())
