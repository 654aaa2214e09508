# shellcheck shell=bash
# Shared by the editor's window tests (gui_centaur_test.sh, gui_pose_test.sh,
# gui_proportions_test.sh, gui_wings_test.sh): a fresh home and animal library, a whole animal's
# document, and the xdotool helpers that drive the window by the positions the app writes to its
# layout file (BM_EDITOR_LAYOUT). Source it after setting TEST (the test's name, for messages), EXE
# (the beastmaster executable), SRC (the source tree) and OUT (the test's folder).

# gui_setup ANIMAL...: checks for an X server and the tools, makes $OUT afresh with a home, config
# and state of its own and a library of only ANIMAL..., and turns the desktop's file dialogs off.
gui_setup() {
  if [ -z "${DISPLAY:-}" ]; then
    echo "$TEST: DISPLAY is not set: this test needs an X server (run it under xvfb-run, as ./test.sh does)" >&2
    exit 1
  fi
  for tool in xdotool python3; do
    command -v $tool >/dev/null || { echo "$TEST: $tool is not installed" >&2; exit 1; }
  done
  rm -rf "$OUT" && mkdir -p "$OUT/home" "$OUT/lib/animals"
  export HOME=$OUT/home XDG_CONFIG_HOME=$OUT/config XDG_STATE_HOME=$OUT/state BM_EDITOR_LAYOUT=$OUT/layout.txt
  for animal in "$@"; do ln -s "$(realpath "$SRC/assets/animals/$animal")" "$OUT/lib/animals/"; done
  export BEASTMASTER_LIBRARY=$OUT/lib/animals
  export BM_NATIVE_DIALOGS=0
}

# gui_whole_animal ANIMAL DOC [head-out]: DOC holds every part of ANIMAL, connected chest outwards
# as File > New from animal makes it; the neck connects to the head (out Neck, in Head), or with
# head-out the head to the neck.
gui_whole_animal() {
  python3 - "$1" "$2" "${3:-neck-out}" <<'PY'
import json, sys
animal, path, head = sys.argv[1:4]
centre = ["Chest", "Neck", "Head", "Abdomen", "Tail"]
chains = {"Chest": ["UpperArm", "Forearm", "Manus"], "Abdomen": ["Thigh", "LowerLeg", "Pes"]}
neck = ("Head", "Neck") if head == "head-out" else ("Neck", "Head")
slots, conns = list(centre), [("Neck", "Chest"), neck, ("Abdomen", "Chest"), ("Tail", "Abdomen")]
for trunk, chain in chains.items():
    for side in ("Lt", "Rt"):
        parent = trunk
        for r in chain:
            slots.append(side + r)
            conns.append((side + r, parent))
            parent = side + r
json.dump({"format": "beastmaster-creature", "version": 1, "parts": [{"slot": s, "animal": animal} for s in slots],
           "connections": [{"out": o, "in": i} for o, i in conns]}, open(path, "w"), indent=1)
PY
}

fail() { echo "$TEST: $*" >&2; echo "--- layout:" >&2; cat "$BM_EDITOR_LAYOUT" >&2 || true; cat "$OUT/stderr.txt" >&2; exit 1; }
wait_for() {  # wait_for REGEX [seconds]: until the layout file has a matching line
  local t=$(( ${2:-20} * 10 ))
  for ((i = 0; i < t; i++)); do
    grep -qE "$1" "$BM_EDITOR_LAYOUT" 2>/dev/null && return 0
    kill -0 "$PID" 2>/dev/null || fail "the editor exited early"
    sleep 0.1
  done
  fail "timed out waiting for '$1'"
}
centre() {  # centre NAME: "x y" of a widget rectangle or point in the layout file
  awk -v n="$1" '$1 == n { printf "%d %d\n", $2 + $4 / 2, $3 + $5 / 2 }' "$BM_EDITOR_LAYOUT"
}
click() { xdotool mousemove --window "$WID" "$1" "$2"; sleep 0.3; xdotool click 1; sleep 0.4; }
keys() { for k in "$@"; do xdotool keydown "$k"; done; sleep 0.3; for ((i = $#; i > 0; i--)); do xdotool keyup "${!i}"; done; sleep 0.4; }

# gui_start DOC [SCREENSHOT]: the editor on DOC (taking SCREENSHOT of its window on exit), its
# window found (WID) and the document opened; PID is the editor's, killed if the test stops.
gui_start() {
  rm -f "$BM_EDITOR_LAYOUT"  # so that what is waited for is this window's
  local shot=()
  [ -n "${2:-}" ] && shot=(--screenshot-on-exit "$2")
  "$EXE" "$1" "${shot[@]}" > "$OUT/stdout.txt" 2> "$OUT/stderr.txt" &
  PID=$!
  trap 'kill "$PID" 2>/dev/null || true' EXIT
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

# gui_quit: Ctrl+Q, and the editor must exit, without an error.
gui_quit() {
  keys ctrl q
  for ((i = 0; i < 100; i++)); do kill -0 "$PID" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$PID" 2>/dev/null && fail "the editor did not quit on Ctrl+Q"
  wait "$PID" || fail "the editor exited with an error"
  trap - EXIT
}
