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
if [ -z "${DISPLAY:-}" ]; then
  echo "gui_centaur_test: DISPLAY is not set: this test needs an X server (run it under xvfb-run, as ./test.sh does)" >&2
  exit 1
fi
for tool in xdotool python3; do
  command -v $tool >/dev/null || { echo "gui_centaur_test: $tool is not installed" >&2; exit 1; }
done
rm -rf "$OUT" && mkdir -p "$OUT/home" "$OUT/lib/animals"
export HOME=$OUT/home XDG_CONFIG_HOME=$OUT/config XDG_STATE_HOME=$OUT/state BM_EDITOR_LAYOUT=$OUT/layout.txt
ln -s "$(realpath "$SRC/assets/animals/horse")" "$(realpath "$SRC/assets/animals/human")" \
  "$(realpath "$SRC/assets/animals/eagle")" "$OUT/lib/animals/"
export BEASTMASTER_LIBRARY=$OUT/lib/animals
export BM_NATIVE_DIALOGS=0
DOC=$OUT/horse.beast.json
# A whole horse, connected chest outwards (as File > New from animal makes it).
python3 - "$DOC" <<'PY'
import json, sys
centre = ["Chest", "Neck", "Head", "Abdomen", "Tail"]
chains = {"Chest": ["UpperArm", "Forearm", "Manus"], "Abdomen": ["Thigh", "LowerLeg", "Pes"]}
slots, conns = list(centre), [("Neck", "Chest"), ("Neck", "Head"), ("Abdomen", "Chest"), ("Tail", "Abdomen")]
for trunk, chain in chains.items():
    for side in ("Lt", "Rt"):
        parent = trunk
        for r in chain:
            slots.append(side + r)
            conns.append((side + r, parent))
            parent = side + r
json.dump({"format": "beastmaster-creature", "version": 1, "parts": [{"slot": s, "animal": "horse"} for s in slots],
           "connections": [{"out": o, "in": i} for o, i in conns]}, open(sys.argv[1], "w"), indent=1)
PY

fail() { echo "gui_centaur_test: $*" >&2; echo "--- layout:" >&2; cat "$BM_EDITOR_LAYOUT" >&2 || true; cat "$OUT/stderr.txt" >&2; exit 1; }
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

"$EXE" "$DOC" --screenshot-on-exit "$OUT/window.png" > "$OUT/stdout.txt" 2> "$OUT/stderr.txt" &
PID=$!
trap 'kill $PID 2>/dev/null || true' EXIT
wait_for '^part:Chest '
WID=$(xdotool search --name '^beastmaster$' | head -1)
[ -n "$WID" ] || fail "no window titled beastmaster"
wait_for '^status ok opened '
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
keys ctrl q
for ((i = 0; i < 100; i++)); do kill -0 $PID 2>/dev/null || break; sleep 0.1; done
kill -0 $PID 2>/dev/null && fail "the editor did not quit on Ctrl+Q"
wait $PID || fail "the editor exited with an error"
trap - EXIT

python3 - "$DOC" <<'PY' || fail "the saved document is not a dog with an eagle's wing pair"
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
