#!/usr/bin/env bash
# Pose mode in the real editor window (issue 14 item 4), driven by xdotool as gui_wings_test.sh
# drives it: open the griffin, P enters pose mode, Pose > Walk poses it (one undo step), Ctrl+Z
# takes the pose back and Ctrl+Y brings it again, a click on the head selects a head joint and a
# drag on a ring of the gizmo turns it (another undo step); save, quit, check the saved document's
# pose, then open it again and find the same pose. Positions come from the app's layout file.
# usage: gui_pose_test.sh BEASTMASTER_EXE SOURCE_DIR [OUT_DIR]
set -euo pipefail
EXE=$1
SRC=$2
OUT=${3:-$(mktemp -d)}
TEST=gui_pose_test
# shellcheck source=tests/app/gui_lib.sh
source "$(dirname "$0")/gui_lib.sh"
gui_setup lion eagle
DOC=$OUT/griffin.beast.json
# The griffin at rest: the example's raised wings (its saved pose) taken off, so the counts below
# start from no posed joint.
python3 - "$SRC/assets/examples/griffin.beast.json" "$DOC" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d.pop("pose", None)
json.dump(d, open(sys.argv[2], "w"), indent=1)
PY

posed() { sed -n 's/^posemode .* posed \([0-9]*\)$/\1/p' "$BM_EDITOR_LAYOUT"; }

gui_start "$DOC"
wait_for '^posemode off joint none posed 0$'
keys p
wait_for '^posemode on '
wait_for '^joint:Tail_Caudal01 '
click $(centre menu:Pose)
wait_for '^menu:Pose:walk '
grep -q '^menu:Pose:rear-up ' "$BM_EDITOR_LAYOUT" || fail "a quadruped is not offered Rear up"
grep -q '^menu:Pose:wings-spread ' "$BM_EDITOR_LAYOUT" || fail "the griffin is not offered Wings spread"
click $(centre menu:Pose:walk)
wait_for '^status ok pose: Walk'
wait_for '^undo 1$'
walked=$(posed)
[ "$walked" -gt 4 ] || fail "Walk turned $walked joints"
keys ctrl z
wait_for '^status ok undid pose: Walk'
wait_for ' posed 0$'
keys ctrl y
wait_for '^status ok redid pose: Walk'
wait_for " posed $walked\$"

# A click on the head selects one of its joints; a drag on a gizmo ring turns it.
click $(centre joint:Head_Skull)
wait_for '^posemode on joint Head_'
wait_for '^posegizmo:X '
read -r gx gy <<< "$(centre posegizmo:X)"
xdotool mousemove --window "$WID" "$gx" "$gy"; sleep 0.3
xdotool mousedown 1; sleep 0.2
for step in 1 2 3 4 5 6; do xdotool mousemove --window "$WID" $((gx + 8 * step)) $((gy + 10 * step)); sleep 0.15; done
xdotool mouseup 1; sleep 0.5
wait_for '^status ok turn Head_'
wait_for '^undo 2$'
after=$(posed)
[ "$after" -gt "$walked" ] || fail "the head turn posed no new joint ($after joints, $walked after Walk)"

keys ctrl s
wait_for '^status ok saved '
gui_quit
python3 - "$DOC" "$after" <<'PY' || fail "the saved document does not hold the pose"
import json, sys
d = json.load(open(sys.argv[1]))
pose = d["pose"]
assert len(pose) == int(sys.argv[2]), (len(pose), sys.argv[2])
assert any(k.startswith("Head_") for k in pose), sorted(pose)
assert all(len(v) == 3 and all(abs(a) <= 180 for a in v) for v in pose.values()), pose
assert "LtUpperArm_Humerus" in pose and "RtThigh_Femur" in pose, sorted(pose)
print("saved document OK: %d joints posed" % len(pose))
PY

# Opened again, the creature is in the saved pose.
gui_start "$DOC"
wait_for " posed $after\$"
gui_quit
echo "gui_pose_test: OK"
