#!/usr/bin/env bash
# The desktop's file dialog from a real editor window (Xvfb, xdotool): with no portal on the
# session bus the editor falls back to the real zenity. A new creature's Save starts in the
# documents folder (a fresh $HOME, so ~/Documents, made on first use) with the suggested name;
# while zenity is open the editor keeps drawing (its "waiting" note appears); a cancelled export
# writes nothing; an export chosen in zenity shows our options with the chosen path, then
# writes; F12 puts the window picture in the documents folder too.
# usage: gui_native_dialogs_test.sh BEASTMASTER_EXE SOURCE_DIR [OUT_DIR]
set -euo pipefail
EXE=$1
SRC=$2
OUT=${3:-$(mktemp -d)}
if [ -z "${DISPLAY:-}" ]; then
  echo "gui_native_dialogs: DISPLAY is not set: run it under xvfb-run, as ./test.sh does" >&2
  exit 1
fi
for tool in xdotool zenity; do
  command -v $tool >/dev/null || { echo "gui_native_dialogs: $tool is not installed (scripts/deps.sh test)" >&2; exit 1; }
done
rm -rf "$OUT" && mkdir -p "$OUT/home"
export HOME=$OUT/home XDG_CONFIG_HOME=$OUT/config XDG_STATE_HOME=$OUT/state BM_EDITOR_LAYOUT=$OUT/layout.txt
export BEASTMASTER_LIBRARY=$SRC/assets/animals/dog
export BM_NATIVE_DIALOGS=1 XDG_CURRENT_DESKTOP=GNOME NO_AT_BRIDGE=1
export DBUS_SESSION_BUS_ADDRESS=unix:path=$OUT/no-bus  # no portal: the next in line is zenity
DOCS=$HOME/Documents

"$EXE" > "$OUT/stdout.txt" 2> "$OUT/stderr.txt" &
PID=$!
trap 'kill $PID 2>/dev/null || true' EXIT
fail() { echo "gui_native_dialogs: $*" >&2; echo "--- layout:" >&2; cat "$BM_EDITOR_LAYOUT" >&2 || true; cat "$OUT/stderr.txt" >&2; exit 1; }
wait_for() {  # wait_for REGEX [seconds]: until the layout file has a matching line
  local t=$(( ${2:-20} * 10 ))
  for ((i = 0; i < t; i++)); do
    grep -qE "$1" "$BM_EDITOR_LAYOUT" 2>/dev/null && return 0
    kill -0 $PID 2>/dev/null || fail "the editor exited early"
    sleep 0.1
  done
  fail "timed out waiting for '$1'"
}
centre() { awk -v n="$1" '$1 == n { printf "%d %d\n", $2 + $4 / 2, $3 + $5 / 2 }' "$BM_EDITOR_LAYOUT"; }
click() { xdotool mousemove --window "$WID" $1 $2; sleep 0.3; xdotool click 1; sleep 0.4; }
keys() { for k in "$@"; do xdotool keydown "$k"; done; sleep 0.3; for ((i = $#; i > 0; i--)); do xdotool keyup "${!i}"; done; sleep 0.4; }
zenity_window() {  # zenity_window TITLE: waits for zenity's window and gives it the keyboard
  for ((i = 0; i < 200; i++)); do
    ZID=$(xdotool search --name "^$1\$" 2>/dev/null | head -1 || true)
    [ -n "$ZID" ] && { sleep 0.5; xdotool windowfocus --sync "$ZID"; sleep 0.3; return 0; }
    sleep 0.1
  done
  fail "no zenity window titled '$1'"
}
editor_keys() { xdotool mousemove --window "$WID" 900 500; sleep 0.3; }  # the pointer back over the editor

wait_for '^combo:Head '
WID=$(xdotool search --name '^beastmaster$' | head -1)
[ -n "$WID" ] || fail "no window titled beastmaster"
click $(centre combo:Head)
wait_for '^item:Head:dog '
click $(centre item:Head:dog)
wait_for '^status ok Head: Dog'
[ ! -e "$DOCS" ] || fail "the documents folder was made before anything was written"

# Save an untitled creature: zenity opens in ~/Documents with the suggested name; Return saves.
keys ctrl s
zenity_window 'beastmaster: Save the creature as'
wait_for '^dialog:native-wait '  # the editor drew its note while zenity was open
xdotool key Return
editor_keys
wait_for '^status ok saved ~/Documents/creature.beast.json'
[ -s "$DOCS/creature.beast.json" ] || fail "no $DOCS/creature.beast.json"
grep -q '^dialog:native-wait ' "$BM_EDITOR_LAYOUT" && fail "the waiting note stayed after zenity closed"

# Export > OBJ, cancelled in zenity: nothing written, nothing said.
click $(centre menu:Export)
wait_for '^menu:Export:OBJ '
click $(centre menu:Export:OBJ)
zenity_window 'beastmaster: Export OBJ'
xdotool key Escape
editor_keys
for ((i = 0; i < 50; i++)); do grep -q '^dialog:native-wait ' "$BM_EDITOR_LAYOUT" || break; sleep 0.1; done
grep -q '^dialog:native-wait ' "$BM_EDITOR_LAYOUT" && fail "the waiting note stayed after zenity was cancelled"
grep -q '^dialog:ok ' "$BM_EDITOR_LAYOUT" && fail "a cancelled export went on to its options"
grep -q '^status ok saved ~/Documents/creature.beast.json' "$BM_EDITOR_LAYOUT" || fail "a cancelled export changed the status line"
[ ! -e "$DOCS/creature.obj" ] || fail "a cancelled export wrote $DOCS/creature.obj"

# Export > OBJ, chosen in zenity: our dialog shows the path and the options, Return writes it.
click $(centre menu:Export)
wait_for '^menu:Export:OBJ '
click $(centre menu:Export:OBJ)
zenity_window 'beastmaster: Export OBJ'
xdotool key Return
editor_keys
wait_for '^dialog:change '
grep -q '^dialog:path ' "$BM_EDITOR_LAYOUT" && fail "the typed path field is shown after zenity chose the path"
keys Return
wait_for '^status ok exported ~/Documents/creature.obj'
grep -q '^f ' "$DOCS/creature.obj" || fail "the OBJ export has no faces"

keys F12
wait_for '^status ok wrote ~/Documents/beastmaster-window-[0-9-]+\.png'
ls "$DOCS"/beastmaster-window-*.png >/dev/null || fail "F12 wrote no picture into $DOCS"
keys ctrl q
for ((i = 0; i < 100; i++)); do kill -0 $PID 2>/dev/null || break; sleep 0.1; done
kill -0 $PID 2>/dev/null && fail "the editor did not quit on Ctrl+Q"
wait $PID || fail "the editor exited with an error"
trap - EXIT
echo "gui_native_dialogs: OK"
