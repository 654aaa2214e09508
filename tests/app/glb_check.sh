#!/usr/bin/env bash
# The griffin example's glb exports, a node per part (the cage) and merged (the smooth surface at
# one level): the Khronos glTF validator finds no error and no warning in either, and each holds the
# OBJ's surface corner for corner, with its UVs and normals (tests/tools/same_surface.py).
# usage: glb_check.sh BEASTMASTER_EXE SOURCE_DIR OUT_DIR
set -euo pipefail
EXE=$1
SRC=$2
OUT=$3
TOOLS=$SRC/tests/tools
[ -d "$TOOLS/node_modules/gltf-validator" ] && command -v node >/dev/null ||
  { echo "glb_check: the Khronos glTF validator is not installed (scripts/deps.sh test runs npm ci --prefix tests/tools)" >&2; exit 1; }
rm -rf "$OUT" && mkdir -p "$OUT"
DOC=$SRC/assets/examples/griffin.beast.json
"$EXE" assemble "$DOC" --obj "$OUT/cage.obj" --normals --glb "$OUT/parts.glb" > /dev/null
"$EXE" assemble "$DOC" --obj "$OUT/smooth.obj" --normals --glb "$OUT/merged.glb" --merged --smooth-mesh 1 > /dev/null
for glb in parts merged; do
  report=$(node "$TOOLS/validate_gltf.js" "$OUT/$glb.glb")
  echo "glb_check: $glb.glb: $report" | cut -c1-300
  case $report in
    *'"errors":0,"warnings":0,'*) ;;
    *) echo "glb_check: $glb.glb is not valid without warnings" >&2; exit 1 ;;
  esac
done
python3 "$TOOLS/same_surface.py" "$OUT/cage.obj" "$OUT/parts.glb"
python3 "$TOOLS/same_surface.py" "$OUT/smooth.obj" "$OUT/merged.glb"
