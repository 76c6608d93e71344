#!/usr/bin/env bash
# Runs every file in a folder through `nsc check`: each must end with exit 0 (valid scene) or
# 65 (scene error, reported), within 60 s (generous: ASan builds are slow), and print no
# sanitizer report. Anything else - a signal, an abort, another exit code, a hang - is a failure
# naming the file.
#   run_regressions.sh NSC REGRESSIONS_DIR
set -u
nsc=$1
dir=$2
[[ -x "$nsc" ]] || { echo "fuzz.regressions: no nsc executable at $nsc" >&2; exit 1; }
shopt -s nullglob
files=("$dir"/*)
if [[ ${#files[@]} -eq 0 ]]; then
  echo "fuzz.regressions: no inputs in $dir" >&2; exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
for f in "${files[@]}"; do
  [[ -f "$f" ]] || continue
  name=$(basename "$f")
  # Copy under a scene extension, so an input that includes itself (cycles) stays inside work/.
  cp "$f" "$work/input.nsc"
  timeout 60 "$nsc" check "$work/input.nsc" >"$work/out" 2>"$work/err"
  rc=$?
  if [[ $rc -ne 0 && $rc -ne 65 ]] || grep -q "ERROR: AddressSanitizer\|runtime error:\|LeakSanitizer" "$work/err"; then
    if [[ $rc -eq 124 ]]; then why="timed out after 60 s"; else why="exit $rc"; fi
    echo "FAIL $name: $why"
    tail -n 25 "$work/err" | sed 's/^/    /'
    failed=$((failed + 1))
  else
    passed=$((passed + 1))
  fi
done
echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
