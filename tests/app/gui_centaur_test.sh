#!/usr/bin/env bash
# A centaur made in the real editor window (issue 13 item 4, the second trunk), driven by xdotool
# as gui_test.sh drives it: open a whole horse, choose "Front trunk (centaur)" > Human, see the
# nine parts in the view and the horse's neck and head gone, click one (it alone is selected),
# undo and redo the trunk, save; then check the saved document (version 2, the human chest
# attached to the chest's front and connected, its neck, head and arms hanging from it) and the
# window screenshot the app took on exit. Positions come from the app's layout file.
# usage: gui_centaur_test.sh BEASTMASTER_EXE SOURCE_DIR [OUT_DIR]
set -euo pipefail
EXE=$1
SRC=$2
OUT=${3:-$(mktemp -d)}
TEST=gui_centaur_test
# shellcheck source=tests/app/gui_lib.sh
source "$(dirname "$0")/gui_lib.sh"
gui_setup horse human eagle
DOC=$OUT/horse.beast.json
gui_whole_animal horse "$DOC"

gui_start "$DOC" "$OUT/window.png"
grep -q '^part:Chest#2 ' "$BM_EDITOR_LAYOUT" && fail "the horse has a second trunk before one was added"

# Front trunk (centaur) > Human: nine parts on the horse's front, its neck and head gone, one undo step.
click $(centre combo:fronttrunk)
wait_for '^fronttrunk:human '
click $(centre fronttrunk:human)
wait_for "^status ok Front trunk: Human on the chest's front in place of its neck and head, connected"
for s in Chest#2 Neck#2 Head#2 LtUpperArm#3 LtForearm#3 LtManus#3 RtUpperArm#3 RtForearm#3 RtManus#3; do wait_for "^part:$s "; done
for ((i = 0; i < 30; i++)); do grep -q '^part:Neck ' "$BM_EDITOR_LAYOUT" || break; sleep 0.1; done
grep -qE '^part:(Neck|Head) ' "$BM_EDITOR_LAYOUT" && fail "the horse kept its neck or head under the human torso"
wait_for '^combo:Head#2 '  # its selectors are shown
wait_for '^undo 1$'

# A click on a part of the torso selects it alone.
click $(centre part:Chest#2)
wait_for '^selection Chest#2$'
wait_for '^status ok selected Second chest: Human'

keys ctrl z
wait_for '^status ok undid Front trunk: Human'
wait_for '^part:Neck '
for ((i = 0; i < 30; i++)); do grep -q '^part:Chest#2 ' "$BM_EDITOR_LAYOUT" || break; sleep 0.1; done
grep -q '^part:Chest#2 ' "$BM_EDITOR_LAYOUT" && fail "undo left the second trunk in the view"
keys ctrl y
wait_for '^status ok redid Front trunk: Human'
wait_for '^part:RtManus#3 '

# Wings too (a winged centaur): both groups' selectors would run past the window, so a switch
# lists one group at a time, and the whole left panel stays above the status bar.
click $(centre combo:backpair)
wait_for '^backpair:eagle '
click $(centre backpair:eagle)
wait_for '^status ok Back pair: '
wait_for '^extras:fronttrunk '
wait_for '^combo:LtUpperArm#2 '  # the group just chosen is listed
grep -q '^combo:Head#2 ' "$BM_EDITOR_LAYOUT" && fail "both groups' selectors are listed at once"
click $(centre extras:fronttrunk)
wait_for '^combo:Head#2 '
for ((i = 0; i < 30; i++)); do grep -q '^combo:LtUpperArm#2 ' "$BM_EDITOR_LAYOUT" || break; sleep 0.1; done
grep -q '^combo:LtUpperArm#2 ' "$BM_EDITOR_LAYOUT" && fail "the switch left the back pair's selectors listed"
status_top=$(awk '$1 == "view" { print $3 + $5 }' "$BM_EDITOR_LAYOUT")
awk -v top="$status_top" '$2 < 640 && $5 > 0 && $3 + $5 > top { print; bad = 1 } END { exit bad }' "$BM_EDITOR_LAYOUT" ||
  fail "the parts panel runs past the view's bottom ($status_top px) with both groups"
keys ctrl z
wait_for '^status ok undid Back pair'
for ((i = 0; i < 30; i++)); do grep -q '^part:LtUpperArm#2 ' "$BM_EDITOR_LAYOUT" || break; sleep 0.1; done

keys ctrl s
wait_for '^status ok saved '
gui_quit

python3 - "$DOC" <<'PY' || fail "the saved document is not a horse with a human torso"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["version"] == 2, d["version"]
parts = {p["slot"]: p for p in d["parts"]}
trunk = ["Chest#2", "Neck#2", "Head#2"] + [s + r + "#3" for s in ("Lt", "Rt") for r in ("UpperArm", "Forearm", "Manus")]
assert "Neck" not in parts and "Head" not in parts, parts.keys()
assert len(parts) == 15 + 9 and all(parts[s]["animal"] == "human" and parts[s].get("snap") for s in trunk), parts.keys()
assert parts["Chest#2"]["attach"] == {"to": "Chest", "site": "front"}, parts["Chest#2"]
assert parts["Chest#2"].get("scale", 1) != 1, "the torso was not sized to its socket: %r" % parts["Chest#2"]
conns = [(c["out"], c["in"]) for c in d["connections"]]
want = [("Chest#2", "Chest"), ("Neck#2", "Chest#2"), ("Neck#2", "Head#2")]
for side in ("Lt", "Rt"):
    want += [(side + "UpperArm#3", "Chest#2"), (side + "Forearm#3", side + "UpperArm#3"), (side + "Manus#3", side + "Forearm#3")]
for c in want:
    assert c in conns, (c, conns)
assert all(parts[s]["animal"] == "horse" for s in parts if s not in trunk)
print("saved document OK: a horse with a human torso, %d connections" % len(conns))
PY
[ -s "$OUT/window.png" ] || fail "no window screenshot"
echo "gui_centaur_test: OK (window screenshot: $OUT/window.png)"
