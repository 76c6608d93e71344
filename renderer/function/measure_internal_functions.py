#!/usr/bin/env python3
"""Measures POV-Ray's internal functions at the points internal_functions_test.cpp lists.

    python3 renderer/function/measure_internal_functions.py [--write]

Reads the rows `{N, {x, y, z, ...}, value},  // name` of kMeasured in
renderer/function/internal_functions_test.cpp, evaluates internal(N) at each row's arguments
with POV-Ray (a scene that #includes functions.inc and prints every value with #debug, run as
`povray +Imeasure.pov -D +W8 +H8` in a temporary folder), and prints the rows with POV-Ray's
values. With --write it puts those values into the test file.

A row may end with a noise generator, `{N, {...}, value, G},`: it is measured after
`global_settings { noise_generator G }` (the others under POV-Ray's default, 2). f_ridged_mf
keeps what its first call passes (see internal/noise_functions.cpp), so each of its rows is
measured with a function of its own, `function { internal(59) }`, as the test calls it afresh.
"""
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
TEST = os.path.join(HERE, 'internal_functions_test.cpp')
ROW = re.compile(r'^(\s*\{(\d+), \{([^}]*)\}, )([^},]+)((?:, (\d))?\},\s*// (\S+))$', re.M)

# One value per line, as mantissa and exponent: POV-Ray's str() has no exponent form, and
# 17 significant digits keep the comparison at the last bit or two.
SCENE_HEAD = r'''#version 3.7;
#include "functions.inc"
#declare F_internal_77 = function { internal(77) }
#macro Show(V)
  #if (V = 0)
    #debug "R 0\n"
  #else
    #local E = floor(log(abs(V)));
    #debug concat("R ", str(V / pow(10, E), 0, 16), "e", str(E, 0, 0), "\n")
  #end
#end
'''


def main():
    text = open(TEST).read()
    rows = ROW.findall(text)
    lines = [SCENE_HEAD]
    generator = '2'
    fresh = 0
    for _, number, args, _, _, row_generator, name in rows:
        row_generator = row_generator or '2'
        if row_generator != generator:
            generator = row_generator
            lines.append('global_settings { noise_generator %s }\n' % generator)
        function = 'F_internal_77' if number == '77' else name
        if number == '59':
            fresh += 1
            function = 'F_fresh_%d' % fresh
            lines.append('#declare %s = function { internal(59) }\n' % function)
        lines.append('Show(%s(%s))\n' % (function, args))
    with tempfile.TemporaryDirectory() as folder:
        open(os.path.join(folder, 'measure.pov'), 'w').write(''.join(lines))
        result = subprocess.run(['povray', '+Imeasure.pov', '-D', '+W8', '+H8'], cwd=folder,
                                capture_output=True, text=True)
    values = re.findall(r'^R (\S+)$', result.stderr, re.M)
    if len(values) != len(rows):
        sys.exit('povray printed %d values for %d rows:\n%s' %
                 (len(values), len(rows), result.stderr[-3000:]))
    measured = iter(values)
    updated = ROW.sub(lambda m: m.group(1) + next(measured) + m.group(5), text)
    if '--write' in sys.argv:
        open(TEST, 'w').write(updated)
    else:
        sys.stdout.write(''.join(m.group(0) + '\n' for m in ROW.finditer(updated)))


if __name__ == '__main__':
    main()
