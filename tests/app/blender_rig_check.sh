#!/usr/bin/env bash
# The griffin example's rigged glb (assemble --rig), with default and with Rigify names: the Khronos
# glTF validator finds no error and no warning in either, then Blender 3.4's own glTF importer
# reads it as one armature and one skinned mesh and a 30-degree turn of the left thigh moves the
# left leg and nothing of the head, the tail or the other limbs (tests/tools/blender_rig_check.py);
# and a posed rig (--pose) imports posed, skinned by Blender as our posed OBJ is (blender_pose_check.py).
# Blender and the validator are installed by scripts/deps.sh test; without them this test fails.
# usage: blender_rig_check.sh BEASTMASTER_EXE SOURCE_DIR OUT_DIR
set -euo pipefail
EXE=$1
SRC=$2
OUT=$3
TOOLS=$SRC/tests/tools
command -v blender >/dev/null || { echo "blender_rig_check: blender is not installed (scripts/deps.sh test installs it)" >&2; exit 1; }
[ -d "$TOOLS/node_modules/gltf-validator" ] && command -v node >/dev/null ||
  { echo "blender_rig_check: the Khronos glTF validator is not installed (scripts/deps.sh test runs npm ci --prefix tests/tools)" >&2; exit 1; }
rm -rf "$OUT" && mkdir -p "$OUT"
DOC=$SRC/assets/examples/griffin.beast.json
"$EXE" assemble "$DOC" --rig "$OUT/rig.glb" > "$OUT/assemble.txt"
"$EXE" assemble "$DOC" --rig "$OUT/rigify.glb" --rig-names rigify --rig-bones >> "$OUT/assemble.txt"
for glb in rig rigify; do
  report=$(node "$TOOLS/validate_gltf.js" "$OUT/$glb.glb")
  echo "blender_rig_check: $glb.glb: $report" | cut -c1-300
  case $report in
    *'"errors":0,"warnings":0,'*) ;;
    *) echo "blender_rig_check: $glb.glb is not valid without warnings" >&2; exit 1 ;;
  esac
done
export BLENDER_USER_CONFIG=$OUT/blender/config BLENDER_USER_SCRIPTS=$OUT/blender/scripts BLENDER_USER_DATAFILES=$OUT/blender/data
blender -b --factory-startup --python-exit-code 1 --python "$TOOLS/blender_rig_check.py" -- \
  "$OUT/rig.glb" LtThigh_Femur "$OUT/rigify.glb" > "$OUT/blender.txt" 2>&1 || { cat "$OUT/blender.txt" >&2; exit 1; }
grep '^blender_rig_check:' "$OUT/blender.txt"
grep -q '^blender_rig_check: OK$' "$OUT/blender.txt"
# Posed (issue 14 item 4): the griffin walking with its wings folded (its helper joints turned too),
# as a rig whose joints are turned and as our own posed OBJ cage; Blender's skinning of the one
# must be the other.
"$EXE" assemble "$DOC" --pose walk,wings-folded --rig "$OUT/posed.glb" --obj "$OUT/posed.obj" --no-uvs --no-mtl >> "$OUT/assemble.txt"
blender -b --factory-startup --python-exit-code 1 --python "$TOOLS/blender_pose_check.py" -- \
  "$OUT/posed.glb" "$OUT/posed.obj" > "$OUT/blender_pose.txt" 2>&1 || { cat "$OUT/blender_pose.txt" >&2; exit 1; }
grep '^blender_pose_check:' "$OUT/blender_pose.txt"
grep -q '^blender_pose_check: OK$' "$OUT/blender_pose.txt"
