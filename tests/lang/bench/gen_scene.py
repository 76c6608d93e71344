#!/usr/bin/env python3
"""Writes the language benchmark scene: ~1 MB of SDL making ~10,000 objects in loops and
macros (not a test; `cmake --build B --target nsc_lang_bench` runs it and prints the time)."""
import random
import sys

out = sys.argv[1] if len(sys.argv) > 1 else "bench.nsc"
rng = random.Random(1)
lines = [
    "#version 3.7;",
    "global_settings { assumed_gamma 1.0 }",
    "camera { location <0, 20, -60> look_at <0, 0, 0> angle 50 }",
    "light_source { <100, 200, -100> color rgb 1 }",
    "#declare Shiny = finish { phong 0.6 phong_size 60 reflection 0.1 };",
    "#macro Ball(P, R, C) sphere { P, R pigment { color C } finish { Shiny } } #end",
    "#macro Post(P, H) cylinder { P, P + H*y, 0.1 pigment { rgb <0.8, 0.7, 0.6> } } #end",
    "#declare S = seed(7);",
]
blocks = 0
while sum(len(l) + 1 for l in lines) < 1_000_000:
    x, z = rng.uniform(-50, 50), rng.uniform(-50, 50)
    r, g, b = rng.random(), rng.random(), rng.random()
    lines.append(
        "#for (I, 0, 3)\n"
        "  #local Q = <%.4f + I * 0.7, 0.5 + rand(S), %.4f>;\n"
        "  #if (mod(I, 2) = 0)\n"
        "    object { Ball(Q, 0.3 + 0.05 * I, rgb <%.3f, %.3f, %.3f>) rotate <0, %d * I, 0> }\n"
        "  #else\n"
        "    union { Post(Q, 1 + I) box { Q - 0.2, Q + 0.2 } scale <1, 1.%d, 1> translate %.3f * y }\n"
        "  #end\n"
        "#end" % (x, z, r, g, b, rng.randint(1, 90), rng.randint(0, 9), rng.uniform(0, 1)))
    blocks += 1
open(out, "w").write("\n".join(lines) + "\n")
print("%s: %d bytes, %d loops, %d objects" % (out, sum(len(l) + 1 for l in lines), blocks,
                                              blocks * 4))
