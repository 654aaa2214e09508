#!/usr/bin/env bash
# Length per part in the real editor window (issue 13 item 2), driven by xdotool as gui_test.sh
# drives it: open a whole dog, click its neck, type 1.5 into the Length slider (Ctrl-click), see the
# head ride out, undo it (the head comes back), redo, save, quit; then check the saved document and
# reopen it: the neck still has length 1.5 and the head sits where it sat before the save; then
# drag the length handle (Scale mode) and undo that.
# Positions come from the app's layout file.
# usage: gui_proportions_test.sh BEASTMASTER_EXE SOURCE_DIR [OUT_DIR]
set -euo pipefail
EXE=$1
SRC=$2
OUT=${3:-$(mktemp -d)}
TEST=gui_proportions_test
# shellcheck source=tests/app/gui_lib.sh
source "$(dirname "$0")/gui_lib.sh"
gui_setup dog
DOC=$OUT/dog.beast.json
gui_whole_animal dog "$DOC" head-out

with_key() { xdotool mousemove --window "$WID" $2 $3; sleep 0.3; xdotool keydown $1; sleep 0.2; xdotool click 1; sleep 0.2; xdotool keyup $1; sleep 0.4; }
head_x() { awk '$1 == "part:Head" { print $2 }' "$BM_EDITOR_LAYOUT"; }
start() {  # start N: the editor on $DOC (its window's screenshot window<N>.png), the head drawn
  gui_start "$DOC" "$OUT/window$1.png"
  wait_for '^part:Head '
}

start 1
X0=$(head_x)
click $(centre part:Neck)
wait_for '^selection Neck$'
wait_for '^proportions Neck 1 1$'
wait_for '^slider:length '
# Ctrl-click turns the slider into a text field with its value selected; type the new one.
with_key ctrl $(centre slider:length)
sleep 1  # a software-rendered frame or two for the text field to take the keyboard
xdotool key --delay 120 ctrl+a BackSpace 1 period 5; sleep 0.5
xdotool key Return; sleep 0.5
wait_for '^status ok Neck: Dog: length x1\.50, thickness x1\.00'
wait_for '^proportions Neck 1\.5 1$'
wait_for '^undo 1$'
# The dog faces +Z and the side view looks along X: the head rode out, so it is drawn elsewhere.
for ((i = 0; i < 50; i++)); do [ "$(head_x)" != "$X0" ] && break; sleep 0.1; done
X1=$(head_x)
[ "$X1" != "$X0" ] || fail "the head did not move when the neck grew (x $X0)"

keys ctrl z
wait_for '^status ok undid proportions of Neck: Dog'
wait_for '^proportions Neck 1 1$'
for ((i = 0; i < 50; i++)); do [ "$(head_x)" = "$X0" ] && break; sleep 0.1; done
[ "$(head_x)" = "$X0" ] || fail "undo left the head at x $(head_x), not $X0"
keys ctrl y
wait_for '^status ok redid proportions of Neck: Dog'
wait_for '^proportions Neck 1\.5 1$'
keys ctrl s
wait_for '^status ok saved '
gui_quit

python3 - "$DOC" <<'PY' || fail "the saved document is not the dog with a neck of length 1.5"
import json, sys
d = json.load(open(sys.argv[1]))
parts = {p["slot"]: p for p in d["parts"]}
assert parts["Neck"]["length"] == 1.5, parts["Neck"]
assert all("length" not in p and "thickness" not in p for s, p in parts.items() if s != "Neck"), parts
print("saved document OK: the neck has length 1.5, no other part changed")
PY

# Reopened, the document shows the same creature: the neck selected says 1.5 and the head is
# drawn where it was before the save.
start 2
for ((i = 0; i < 50; i++)); do [ "$(head_x)" = "$X1" ] && break; sleep 0.1; done
[ "$(head_x)" = "$X1" ] || fail "reopened, the head is at x $(head_x), not $X1"
click $(centre part:Neck)
wait_for '^selection Neck$'
wait_for '^proportions Neck 1\.5 1$'

# The length handle (Scale mode): dragged outwards along the neck, the neck grows, in one step.
keys r
wait_for '^gizmo:length '
read -r NX NY < <(centre part:Neck)
read -r GX GY < <(centre gizmo:length)
xdotool mousemove --window "$WID" $GX $GY; sleep 0.4
xdotool mousedown 1; sleep 0.3
for k in 1 2 3 4; do xdotool mousemove --window "$WID" $((GX + (GX - NX) * k / 4)) $((GY + (GY - NY) * k / 4)); sleep 0.3; done
wait_for '^status ok lengthening Neck: Dog: x'
xdotool mouseup 1; sleep 0.5
wait_for '^status ok Neck: Dog: length x'
python3 - "$BM_EDITOR_LAYOUT" <<'PY' || fail "the handle did not lengthen the neck"
import sys
line = [l for l in open(sys.argv[1]) if l.startswith("proportions Neck ")][0].split()
assert float(line[2]) > 1.6 and line[3] == "1", line
PY
keys ctrl z
wait_for '^status ok undid proportions of Neck: Dog'
wait_for '^proportions Neck 1\.5 1$'
keys ctrl s
wait_for '^status ok saved '
gui_quit
python3 -c 'import json, sys; p = {q["slot"]: q for q in json.load(open(sys.argv[1]))["parts"]}; assert p["Neck"]["length"] == 1.5, p["Neck"]' "$DOC" ||
  fail "saved after the handle's undo, the neck is not back at 1.5"
[ -s "$OUT/window1.png" ] || fail "no window screenshot"
echo "gui_proportions_test: OK (window screenshots: $OUT/window1.png, $OUT/window2.png)"
