#!/usr/bin/env bash
# Runs a libFuzzer target for DURATION seconds (default 600).
#   tests/fuzz/run_fuzz.sh [DURATION] [extra libFuzzer options...]
# NSC_FUZZ_TARGET chooses it: lang_fuzz (the language front end, the default), io_fuzz (file
# reading and the I/O restrictions), options_fuzz (the command line's option parsing).
# Builds build-fuzz/ (clang, -DNSC_FUZZ=ON) if needed, seeds the corpus from tests/lang/**/*.nsc,
# tests/parity/*.pov, tests/fuzz/corpus/ and examples/, and copies every crash, timeout or
# out-of-memory input it finds into tests/fuzz/regressions/ (run there by ctest fuzz.regressions).
# Fork mode keeps fuzzing past a finding, so one run collects all of them.
# Environment: NSC_FUZZ_BUILD (build folder), NSC_FUZZ_JOBS (parallel fuzzing processes, 1).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
duration=${1:-600}
shift || true
build=${NSC_FUZZ_BUILD:-$root/build-fuzz}
jobs=${NSC_FUZZ_JOBS:-1}
target=${NSC_FUZZ_TARGET:-lang_fuzz}
bash "$root/cmake/install-deps.sh" --fuzz

if [[ ! -f "$build/build.ninja" ]]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DNSC_FUZZ=ON -DBUILD_TESTING=ON
fi
cmake --build "$build" -j2 --target "$target"

corpus=$build/fuzz-corpus-$target        # grows across runs
seeds=$build/fuzz-seeds-$target          # rebuilt from the tests every run
artifacts=$build/fuzz-artifacts-$target
mkdir -p "$corpus" "$artifacts"
rm -rf "$seeds" && mkdir -p "$seeds"
n=0
while IFS= read -r -d '' f; do
  cp "$f" "$seeds/seed-$n-$(basename "$f")"; n=$((n + 1))
done < <(find "$root/tests/lang" "$root/tests/parity" "$root/tests/fuzz/corpus" "$root/examples" \
              -type f \( -name '*.nsc' -o -name '*.pov' -o -name '*.inc' \) -size -64k -print0 2>/dev/null)
if [[ $target == options_fuzz ]]; then
  # argv words separated by NUL: the command lines of the CLI test and a few of its own.
  rm -rf "$seeds" && mkdir -p "$seeds"
  n=0
  for line in "-o a.png --width 64 --height 48" "--frames 1:30 --frame 7 --clock 0:1" \
              "-I lib -D A=1 -DB --max-memory 2G --allow-read /tmp" "--spp 4 --threads 2 --quiet" \
              "--max-loop-iterations 10 --max-array-size 5 --nurbs-method clip"; do
    printf '%s' "$line" | tr ' ' '\0' >"$seeds/seed-$n"; n=$((n + 1))
  done
fi
echo "run_fuzz: $n seed files, corpus $(ls "$corpus" | wc -l) files, $duration s" >&2

# The fuzz target cannot include files beside it; run it in an empty folder so relative
# #include names resolve to nothing the fuzzer can grow into, and the data files its scenes
# write (#fopen ... write, within the file size limit) land there and are removed after.
scratch=$build/fuzz-scratch-$target
rm -rf "$scratch" && mkdir -p "$scratch"
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
set +e
"$build/$target" -max_total_time="$duration" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
    -dict="$root/tests/fuzz/lang.dict" -artifact_prefix="$artifacts/" -print_final_stats=1 \
    -fork="$jobs" -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    "$@" "$corpus" "$seeds" 2>&1 | tee "$build/fuzz-last.log"
rc=${PIPESTATUS[0]}
set -e

found=0
for a in "$artifacts"/crash-* "$artifacts"/timeout-* "$artifacts"/oom-* "$artifacts"/leak-*; do
  [[ -f "$a" ]] || continue
  if [[ $target == options_fuzz ]]; then
    echo "run_fuzz: finding $a (argv words separated by NUL)" >&2
  else
    dest="$root/tests/fuzz/regressions/fuzz-$(basename "$a").nsc"
    if [[ ! -f "$dest" ]]; then cp "$a" "$dest"; echo "run_fuzz: new regression $dest" >&2; fi
  fi
  found=$((found + 1))
done
echo "run_fuzz: libFuzzer exit $rc, $found finding(s) in $artifacts" >&2
exit $rc
