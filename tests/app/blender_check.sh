#!/usr/bin/env bash
# The griffin example exported as OBJ, merged glb and STL, then read by Blender 3.4's own default
# importers in one headless Blender (tests/tools/blender_check.py says what is checked). Blender is
# installed by scripts/deps.sh test; without it this test fails.
# usage: blender_check.sh BEASTMASTER_EXE SOURCE_DIR OUT_DIR
set -euo pipefail
EXE=$1
SRC=$2
OUT=$3
command -v blender >/dev/null || { echo "blender_check: blender is not installed (scripts/deps.sh test installs it)" >&2; exit 1; }
rm -rf "$OUT" && mkdir -p "$OUT"
"$EXE" assemble "$SRC/assets/examples/griffin.beast.json" --obj "$OUT/griffin.obj" --glb "$OUT/griffin.glb" --merged \
  --stl "$OUT/griffin.stl" > "$OUT/assemble.txt"
# Blender's settings and caches stay in the output folder, not in the user's home.
export BLENDER_USER_CONFIG=$OUT/blender/config BLENDER_USER_SCRIPTS=$OUT/blender/scripts BLENDER_USER_DATAFILES=$OUT/blender/data
blender -b --factory-startup --python-exit-code 1 --python "$SRC/tests/tools/blender_check.py" -- \
  "$OUT/griffin.obj" "$OUT/griffin.glb" "$OUT/griffin.stl" 23 > "$OUT/blender.txt" 2>&1 || { cat "$OUT/blender.txt" >&2; exit 1; }
grep '^blender_check:' "$OUT/blender.txt"
grep -q '^blender_check: OK$' "$OUT/blender.txt"
