#!/usr/bin/env python3
"""strip_trims.py IN.inc OUT.inc: the .inc without its trimmed_by blocks.

Until the language reads trimmed patches, the tests check the rest of what `nsc import` writes
(patches, unions, placements, textures) with `nsc check` on this copy."""
import sys

text = open(sys.argv[1]).read()
out, at = [], 0
while True:
    start = text.find("trimmed_by {", at)
    if start < 0:
        out.append(text[at:])
        break
    out.append(text[at:start])
    depth, i = 0, text.index("{", start)
    while True:
        depth += {"{": 1, "}": -1}.get(text[i], 0)
        if depth == 0:
            break
        i += 1
    at = i + 1
open(sys.argv[2], "w").write("".join(out))
