#!/bin/bash
# The stability check must fail when a method does worse than recorded, when a case has no
# recorded row, and when the recorded file is malformed; its counts must not depend on threads. Usage: check_detects_regression.sh NSC DIR
set -u
nsc=$1 dir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
scene=$dir/borders_joins.nsc   # martin has holes at its patch borders (recorded rate > 0)

# 1. martin allowed nothing on a case where it has holes: exit 1 and a FAIL line naming it.
printf 'case,method,rate,allowed\nborders_joins,martin,0,0\n' > "$tmp/tight.csv"
out=$("$nsc" bench --stability "$scene" --methods martin --check "$tmp/tight.csv" 2>/dev/null)
rc=$?
if [ $rc -ne 1 ] || ! grep -q '^FAIL borders_joins martin: rate' <<<"$out"; then
  echo "tightened rate not detected (exit $rc):"; echo "$out"; fail=1
fi

# 2. The recorded rate itself passes (the same run, the checked-in file).
out=$("$nsc" bench --stability "$scene" --methods martin --check "$dir/recorded_rates.csv" 2>/dev/null)
rc=$?
if [ $rc -ne 0 ]; then echo "recorded rate rejected (exit $rc):"; echo "$out"; fail=1; fi

# 3. A case without a recorded row fails.
printf 'case,method,rate,allowed\n' > "$tmp/empty.csv"
out=$("$nsc" bench --stability "$scene" --methods martin --check "$tmp/empty.csv" 2>/dev/null)
rc=$?
if [ $rc -ne 1 ] || ! grep -q 'no recorded rate' <<<"$out"; then
  echo "missing row not detected (exit $rc):"; echo "$out"; fail=1
fi

# 4. A malformed file is an input error (exit 74) naming the line.
printf 'case,method,rate,allowed\nborders_joins,martin,lots\n' > "$tmp/bad.csv"
err=$("$nsc" bench --stability "$scene" --methods martin --check "$tmp/bad.csv" 2>&1 >/dev/null)
rc=$?
if [ $rc -ne 74 ] || ! grep -q 'bad.csv:2: expected case,method,rate,allowed' <<<"$err"; then
  echo "malformed file not rejected (exit $rc): $err"; fail=1
fi

# 5. Usage errors: an unknown method name (exit 2).
"$nsc" bench --stability "$scene" --methods nosuch >/dev/null 2>&1
rc=$?
if [ $rc -ne 2 ]; then echo "unknown method accepted (exit $rc)"; fail=1; fi

# 6. The counts do not depend on the thread count.
"$nsc" bench --stability "$dir/secondary_grazing.nsc" --threads 1 -o "$tmp/t1" >/dev/null 2>&1
"$nsc" bench --stability "$dir/secondary_grazing.nsc" --threads 2 -o "$tmp/t2" >/dev/null 2>&1
if ! cmp -s "$tmp/t1/stability.csv" "$tmp/t2/stability.csv" || [ ! -s "$tmp/t1/stability.csv" ]; then
  echo "counts differ between 1 and 2 threads:"; diff "$tmp/t1/stability.csv" "$tmp/t2/stability.csv"; fail=1
fi

# 7. The random rational cases: a tightened martin row fails, and their figures do not depend
# on the thread count either (reference and methods alike).
printf 'case,method,rate,allowed\nrandom_rational_1,martin,0,0\n' > "$tmp/tight_random.csv"
out=$("$nsc" bench --stability --random 1 --methods martin --width 48 --height 48 \
      --check "$tmp/tight_random.csv" 2>/dev/null)
rc=$?
if [ $rc -ne 1 ] || ! grep -q '^FAIL random_rational_1 martin: rate' <<<"$out"; then
  echo "tightened random rate not detected (exit $rc):"; echo "$out"; fail=1
fi
"$nsc" bench --stability --random 1 --methods clip,martin --width 32 --height 32 --threads 1 \
    -o "$tmp/r1" >/dev/null 2>&1
"$nsc" bench --stability --random 1 --methods clip,martin --width 32 --height 32 --threads 2 \
    -o "$tmp/r2" >/dev/null 2>&1
if ! cmp -s "$tmp/r1/random.csv" "$tmp/r2/random.csv" || [ ! -s "$tmp/r1/random.csv" ]; then
  echo "random-case figures differ between 1 and 2 threads:"; diff "$tmp/r1/random.csv" "$tmp/r2/random.csv"; fail=1
fi

# 8. A random case written as a scene (-o) loads as the same case: the clip-based reference of
# the ordinary suite sees exactly as many NURBS pixels as the subdivision reference has hits.
"$nsc" bench --stability --random 1 --methods clip --width 48 --height 48 -o "$tmp/w" >/dev/null 2>&1
"$nsc" bench --stability "$tmp/w/random_rational_1.nsc" --methods clip --width 48 --height 48 \
    -o "$tmp/w2" >/dev/null 2>&1
generated=$(awk -F, '$2 == "clip" { print $8 }' "$tmp/w/random.csv" 2>/dev/null)
loaded=$(awk -F, '$2 == "clip" { print $6 }' "$tmp/w2/stability.csv" 2>/dev/null)
if [ -z "$generated" ] || [ "$generated" != "$loaded" ]; then
  echo "written random case differs: $generated reference hits, $loaded NURBS pixels loaded"; fail=1
fi

[ $fail -eq 0 ] && echo "stability check: detects regressions"
exit $fail
