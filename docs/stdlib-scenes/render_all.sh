#!/bin/sh
# Re-renders every picture of docs/stdlib.md from the scenes in this folder.
# usage: docs/stdlib-scenes/render_all.sh BUILD_DIR   (BUILD_DIR holds the nsc executable)
set -eu
if [ $# -ne 1 ]; then
  echo "usage: $0 BUILD_DIR" >&2
  exit 2
fi
NSC="$1/nsc"
[ -x "$NSC" ] || { echo "$0: no nsc executable in $1" >&2; exit 2; }
HERE=$(cd "$(dirname "$0")" && pwd)
OUT="$HERE/../images/stdlib"
mkdir -p "$OUT"
for SCENE in "$HERE"/*.nsc; do
  NAME=$(basename "$SCENE" .nsc)
  echo "rendering $NAME"
  "$NSC" render "$SCENE" -o "$OUT/$NAME.png" --width 240 --height 180 --spp 4 --quiet
done
