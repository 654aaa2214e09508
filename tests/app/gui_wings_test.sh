#!/usr/bin/env bash
# A wing pair added to a quadruped in the real editor window (issue 13 item 4), driven by xdotool
# as gui_test.sh drives it: open a whole dog, choose "Back pair (wings)" > Golden eagle, see the six
# parts in the view, click one (it alone is selected), undo and redo the pair, save; then check
# the saved document (version 2, the pair attached to the chest's back and connected) and the
# window screenshot the app took on exit. Positions come from the app's layout file.
# usage: gui_wings_test.sh BEASTMASTER_EXE SOURCE_DIR [OUT_DIR]
set -euo pipefail
EXE=$1
SRC=$2
OUT=${3:-$(mktemp -d)}
TEST=gui_wings_test
# shellcheck source=tests/app/gui_lib.sh
source "$(dirname "$0")/gui_lib.sh"
gui_setup dog eagle
DOC=$OUT/dog.beast.json
gui_whole_animal dog "$DOC"

gui_start "$DOC" "$OUT/window.png"
grep -q '^part:LtUpperArm#2 ' "$BM_EDITOR_LAYOUT" && fail "the dog has a back pair before one was added"

# Back pair (wings) > Golden eagle: six parts on the dog's back, connected, one undo step.
click $(centre combo:backpair)
wait_for '^backpair:eagle '
click $(centre backpair:eagle)
wait_for "^status ok Back pair: Golden eagle on the chest's back, connected"
for s in LtUpperArm#2 LtForearm#2 LtManus#2 RtUpperArm#2 RtForearm#2 RtManus#2; do wait_for "^part:$s "; done
wait_for '^combo:LtForearm#2 '  # its selectors are shown
wait_for '^undo 1$'

# A click on a wing part selects it alone.
click $(centre part:LtForearm#2)
wait_for '^selection LtForearm#2$'
wait_for '^status ok selected Left back forearm: Golden eagle'

keys ctrl z
wait_for '^status ok undid Back pair: Golden eagle'
for ((i = 0; i < 30; i++)); do grep -q '^part:LtUpperArm#2 ' "$BM_EDITOR_LAYOUT" || break; sleep 0.1; done
grep -q '^part:LtUpperArm#2 ' "$BM_EDITOR_LAYOUT" && fail "undo left the back pair in the view"
keys ctrl y
wait_for '^status ok redid Back pair: Golden eagle'
wait_for '^part:RtManus#2 '

keys ctrl s
wait_for '^status ok saved '
gui_quit

python3 - "$DOC" <<'PY' || fail "the saved document is not a dog with an eagle's wing pair"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["version"] == 2, d["version"]
parts = {p["slot"]: p for p in d["parts"]}
pair = ["LtUpperArm#2", "LtForearm#2", "LtManus#2", "RtUpperArm#2", "RtForearm#2", "RtManus#2"]
assert len(parts) == 23 and all(parts[s]["animal"] == "eagle" and parts[s].get("snap") for s in pair), parts.keys()
for s in ("LtUpperArm#2", "RtUpperArm#2"):
    assert parts[s]["attach"] == {"to": "Chest", "site": "back"}, parts[s]
    assert parts[s].get("scale", 1) != 1, "the wing was not sized to its socket: %r" % parts[s]
conns = [(c["out"], c["in"]) for c in d["connections"]]
for side in ("Lt", "Rt"):
    for c in [(side + "UpperArm#2", "Chest"), (side + "Forearm#2", side + "UpperArm#2"), (side + "Manus#2", side + "Forearm#2")]:
        assert c in conns, (c, conns)
assert all(parts[s]["animal"] == "dog" for s in parts if s not in pair)
print("saved document OK: a dog with an eagle's wing pair, %d connections" % len(conns))
PY
[ -s "$OUT/window.png" ] || fail "no window screenshot"
echo "gui_wings_test: OK (window screenshot: $OUT/window.png)"
