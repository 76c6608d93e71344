#!/bin/sh
# Runs `nsc check` on every ```pov block of docs/stdlib.md (each block is a complete scene).
# usage: docs/stdlib-scenes/check_snippets.sh BUILD_DIR   Exit status 0 = every block evaluates.
set -eu
if [ $# -ne 1 ]; then
  echo "usage: $0 BUILD_DIR" >&2
  exit 2
fi
NSC="$1/nsc"
[ -x "$NSC" ] || { echo "$0: no nsc executable in $1" >&2; exit 2; }
HERE=$(cd "$(dirname "$0")" && pwd)
DOC="$HERE/../stdlib.md"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
# Block n goes to $WORK/snippet_n.nsc.
awk -v dir="$WORK" '
  /^```pov[ \t]*$/ { n++; f = sprintf("%s/snippet_%02d.nsc", dir, n); inside = 1; next }
  /^```/ { if (inside) close(f); inside = 0; next }
  inside { print > f }
' "$DOC"
COUNT=0
FAILED=0
for S in "$WORK"/snippet_*.nsc; do
  [ -e "$S" ] || { echo "$0: no pov blocks in $DOC" >&2; exit 1; }
  COUNT=$((COUNT + 1))
  if "$NSC" check "$S" >"$WORK/out.txt" 2>&1; then
    echo "ok      $(basename "$S")  $(head -n 1 "$S")"
  else
    FAILED=$((FAILED + 1))
    echo "FAILED  $(basename "$S")"
    sed 's/^/    /' "$WORK/out.txt"
    sed 's/^/  | /' "$S"
  fi
done
echo "$COUNT blocks, $FAILED failed"
[ "$FAILED" -eq 0 ]
