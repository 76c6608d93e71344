#!/usr/bin/env bash
# depth_test.sh NSC CAD_ORACLE CAD_COMPARE MODEL SIZE LOCATION LOOK_AT ANGLE: camera rays through
# an imported part, nsc against OpenCASCADE. `nsc render --aov` (the Z channel) with the camera
# method seedmap and with clip, and `cad_oracle depth` (IntCurvesFace_ShapeIntersector) with the
# same camera; cad_compare depth wants hit/miss and depth (1e-6 of the diagonal) to agree except
# within a pixel of silhouettes and trim edges (<= 0.1 % of the pixels).
set -euo pipefail
nsc=$1 oracle=$2 compare=$3 model=$4 size=$5 location=$6 lookat=$7 angle=$8
if [ -n "${KEEP:-}" ]; then  # KEEP=DIR keeps the images there (docs/cad.md)
  tmp=$KEEP
  mkdir -p "$tmp"
else
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
fi
"$nsc" import "$model" -o "$tmp/m.inc" --name Part 2>/dev/null
printf '#version 3.7;\n#include "m.inc"\ncamera { location <%s> look_at <%s> right x up y angle %s }\nobject { Part pigment { rgb 1 } }\n' \
  "$location" "$lookat" "$angle" >"$tmp/scene.pov"
"$oracle" depth "$model" "$tmp/oracle.pfm" --width "$size" --height "$size" \
  --location "$location" --look-at "$lookat" --angle "$angle"
# cad_compare reads the EXR through the module that nsc itself loads.
export NSC_EXR_MODULE=${NSC_EXR_MODULE:-$(dirname "$(readlink -f "$nsc")")/nsc_exr.so}
status=0
for method in seedmap clip; do
  "$nsc" render "$tmp/scene.pov" -o "$tmp/$method.png" --aov "$tmp/$method.exr" --width "$size" \
    --height "$size" --nurbs-method "$method" --quiet
  echo -n "$method: "
  "$compare" depth "$model" "$tmp/oracle.pfm" "$tmp/$method.exr" || status=1
done
exit $status
