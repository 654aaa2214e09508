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
if [ -z "${DISPLAY:-}" ]; then
  echo "gui_pose_test: DISPLAY is not set: this test needs an X server (run it under xvfb-run, as ./test.sh does)" >&2
  exit 1
fi
for tool in xdotool python3; do
  command -v $tool >/dev/null || { echo "gui_pose_test: $tool is not installed" >&2; exit 1; }
done
rm -rf "$OUT" && mkdir -p "$OUT/home" "$OUT/lib/animals"
export HOME=$OUT/home XDG_CONFIG_HOME=$OUT/config XDG_STATE_HOME=$OUT/state BM_EDITOR_LAYOUT=$OUT/layout.txt
ln -s "$(realpath "$SRC/assets/animals/lion")" "$(realpath "$SRC/assets/animals/eagle")" "$OUT/lib/animals/"
export BEASTMASTER_LIBRARY=$OUT/lib/animals
export BM_NATIVE_DIALOGS=0
DOC=$OUT/griffin.beast.json
cp "$SRC/assets/examples/griffin.beast.json" "$DOC"

fail() { echo "gui_pose_test: $*" >&2; echo "--- layout:" >&2; cat "$BM_EDITOR_LAYOUT" >&2 || true; cat "$OUT/stderr.txt" >&2; exit 1; }
wait_for() {  # wait_for REGEX [seconds]: until the layout file has a matching line
  local t=$(( ${2:-20} * 10 ))
  for ((i = 0; i < t; i++)); do
    grep -qE "$1" "$BM_EDITOR_LAYOUT" 2>/dev/null && return 0
    kill -0 $PID 2>/dev/null || fail "the editor exited early"
    sleep 0.1
  done
  fail "timed out waiting for '$1'"
}
centre() {  # centre NAME: "x y" of a widget rectangle or point in the layout file
  awk -v n="$1" '$1 == n { printf "%d %d\n", $2 + $4 / 2, $3 + $5 / 2 }' "$BM_EDITOR_LAYOUT"
}
click() { xdotool mousemove --window "$WID" $1 $2; sleep 0.3; xdotool click 1; sleep 0.4; }
keys() { for k in "$@"; do xdotool keydown "$k"; done; sleep 0.3; for ((i = $#; i > 0; i--)); do xdotool keyup "${!i}"; done; sleep 0.4; }
posed() { sed -n 's/^posemode .* posed \([0-9]*\)$/\1/p' "$BM_EDITOR_LAYOUT"; }
start() {
  rm -f "$BM_EDITOR_LAYOUT"  # so that what is waited for is this window's
  "$EXE" "$DOC" > "$OUT/stdout.txt" 2> "$OUT/stderr.txt" &
  PID=$!
  trap 'kill $PID 2>/dev/null || true' EXIT
  wait_for '^part:Chest '
  WID=
  # The X server may be resetting after the last window closed: ask again for a few seconds.
  for ((i = 0; i < 30; i++)); do
    WID=$(xdotool search --name '^beastmaster$' 2>/dev/null | head -1) && [ -n "$WID" ] && break
    sleep 0.2
  done
  [ -n "$WID" ] || fail "no window titled beastmaster"
  wait_for '^status ok opened '
}
quit() {
  keys ctrl q
  for ((i = 0; i < 100; i++)); do kill -0 $PID 2>/dev/null || break; sleep 0.1; done
  kill -0 $PID 2>/dev/null && fail "the editor did not quit on Ctrl+Q"
  wait $PID || fail "the editor exited with an error"
  trap - EXIT
}

start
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
quit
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
start
wait_for " posed $after\$"
quit
echo "gui_pose_test: OK"
