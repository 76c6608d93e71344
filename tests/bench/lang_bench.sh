#!/usr/bin/env bash
# The language benchmark (not a test): generates a ~1 MB scene that builds ~10,000 objects in
# loops and times `nsc check` on it, best of 5 runs. Aim: below 0.2 s.
#   tests/bench/lang_bench.sh NSC [SECTIONS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
nsc=${1:?usage: lang_bench.sh NSC [SECTIONS]}
sections=${2:-200}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene=$work/bench.nsc
python3 "$here/gen_scene.py" "$scene" "$sections"
bytes=$(stat -c %s "$scene")

# One run first: the scene must evaluate without errors, and says how many objects it built.
if ! "$nsc" check "$scene" 2>"$work/err"; then
  echo "lang_bench: nsc check failed on the generated scene:" >&2
  head -n 20 "$work/err" >&2
  exit 1
fi
objects=$(grep -o 'objects built: [0-9]*' "$work/err" | grep -o '[0-9]*$' || echo "?")

# Wall-clock time is what the aim is about; CPU time (user + system) is printed beside it because
# on a shared machine the wall clock also measures the neighbours.
python3 - "$nsc" "$scene" "$bytes" "$objects" <<'PY'
import os, subprocess, sys, time
nsc, scene, size, objects = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
walls, cpus = [], []
for _ in range(5):
    before = os.times()
    t0 = time.perf_counter()
    subprocess.run([nsc, "check", scene], stderr=subprocess.DEVNULL, check=True)
    walls.append(time.perf_counter() - t0)
    after = os.times()
    cpus.append((after.children_user - before.children_user) +
                (after.children_system - before.children_system))
print("lang_bench: scene %.2f MB (%d bytes), %s objects; nsc check best of 5: %.3f s wall, "
      "%.3f s CPU (aim < 0.2 s)" % (size / 1048576.0, size, objects, min(walls), min(cpus)))
PY
