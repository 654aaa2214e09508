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
if [ -z "${DISPLAY:-}" ]; then
  echo "gui_wings_test: DISPLAY is not set: this test needs an X server (run it under xvfb-run, as ./test.sh does)" >&2
  exit 1
fi
for tool in xdotool python3; do
  command -v $tool >/dev/null || { echo "gui_wings_test: $tool is not installed" >&2; exit 1; }
done
rm -rf "$OUT" && mkdir -p "$OUT/home" "$OUT/lib/animals"
export HOME=$OUT/home XDG_CONFIG_HOME=$OUT/config XDG_STATE_HOME=$OUT/state BM_EDITOR_LAYOUT=$OUT/layout.txt
ln -s "$(realpath "$SRC/assets/animals/dog")" "$(realpath "$SRC/assets/animals/eagle")" "$OUT/lib/animals/"
export BEASTMASTER_LIBRARY=$OUT/lib/animals
export BM_NATIVE_DIALOGS=0
DOC=$OUT/dog.beast.json
# A whole dog, connected chest outwards (as File > New from animal makes it).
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
json.dump({"format": "beastmaster-creature", "version": 1, "parts": [{"slot": s, "animal": "dog"} for s in slots],
           "connections": [{"out": o, "in": i} for o, i in conns]}, open(sys.argv[1], "w"), indent=1)
PY

fail() { echo "gui_wings_test: $*" >&2; echo "--- layout:" >&2; cat "$BM_EDITOR_LAYOUT" >&2 || true; cat "$OUT/stderr.txt" >&2; exit 1; }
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
