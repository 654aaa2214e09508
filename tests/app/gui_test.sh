#!/usr/bin/env bash
# A real editor window under X (Xvfb in CI: ./test.sh runs ctest under xvfb-run), driven by
# xdotool: open a document, choose an animal in a selector, click a part (only it is selected),
# Shift-click a second, Connect, a Shift-click and a click on nothing, the hover highlight,
# double-click a part (its whole group), drag a gizmo handle, undo, redo, select two parts in the
# outliner and Connect them, Shift-drag a part (it alone moves), an idle editor's CPU, Enter in
# the quit question (it writes nothing), save, reopen from the Open dialog's listing, the
# examples from the Open dialog, export OBJ from the Export menu (with the defaults, then smooth,
# Z up, millimetres and normals), a merged glb, a screenshot typed as ~/typed, quit; then check
# the saved document, the exports and the window screenshot the app took on exit
# (--screenshot-on-exit). Widget and part positions come from the app's layout file
# (BM_EDITOR_LAYOUT), so nothing here hard-codes pixels.
# usage: gui_test.sh BEASTMASTER_EXE SOURCE_DIR [OUT_DIR]
set -euo pipefail
EXE=$1
SRC=$2
OUT=${3:-$(mktemp -d)}
if [ -z "${DISPLAY:-}" ]; then
  echo "gui_test: DISPLAY is not set: this test needs an X server (run it under xvfb-run, as ./test.sh does)" >&2
  exit 1
fi
for tool in xdotool xprop python3; do
  command -v $tool >/dev/null || { echo "gui_test: $tool is not installed" >&2; exit 1; }
done
rm -rf "$OUT" && mkdir -p "$OUT/home"
export HOME=$OUT/home XDG_CONFIG_HOME=$OUT/config XDG_STATE_HOME=$OUT/state BM_EDITOR_LAYOUT=$OUT/layout.txt
# Two animals in a library folder of their own, with an examples folder beside it (as
# assets/animals and assets/examples are).
mkdir -p "$OUT/lib/animals" "$OUT/lib/examples"
ln -s "$(realpath "$SRC/assets/animals/dog")" "$(realpath "$SRC/assets/animals/eagle")" "$OUT/lib/animals/"
export BEASTMASTER_LIBRARY=$OUT/lib/animals
export BM_NATIVE_DIALOGS=0  # our typed-path dialogs (gui_native_dialogs_test.sh drives the desktop's)
DOC=$OUT/creature.beast.json
cat > "$DOC" <<'JSON'
{ "format": "beastmaster-creature", "version": 1,
  "parts": [ { "slot": "Chest", "animal": "dog" },
             { "slot": "Neck", "animal": "dog", "translate": [0, 0.04, 0.12] } ] }
JSON
cp "$DOC" "$OUT/lib/examples/three_parts.beast.json"
cp "$DOC" "$OUT/as_written.json"

"$EXE" "$DOC" --screenshot-on-exit "$OUT/window.png" --frame-times > "$OUT/stdout.txt" 2> "$OUT/stderr.txt" &
PID=$!
trap 'kill $PID 2>/dev/null || true' EXIT
fail() { echo "gui_test: $*" >&2; echo "--- layout:" >&2; cat "$BM_EDITOR_LAYOUT" >&2 || true; cat "$OUT/stderr.txt" >&2; exit 1; }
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
# The pointer rests a moment before the click, as a hand's does: the editor sees the hover first.
click() { xdotool mousemove --window "$WID" $1 $2; sleep 0.3; xdotool click 1; sleep 0.4; }
keys() { for k in "$@"; do xdotool keydown "$k"; done; sleep 0.3; for ((i = $#; i > 0; i--)); do xdotool keyup "${!i}"; done; sleep 0.4; }
# with_key KEY X Y: a click with KEY held (shift, ctrl).
with_key() { xdotool mousemove --window "$WID" $2 $3; sleep 0.3; xdotool keydown $1; sleep 0.2; xdotool click 1; sleep 0.2; xdotool keyup $1; sleep 0.4; }
double_click() { xdotool mousemove --window "$WID" $1 $2; sleep 0.3; xdotool click --repeat 2 --delay 90 1; sleep 0.4; }
# CPU seconds (user + system) the editor has used so far.
cpu_seconds() { awk -v hz="$(getconf CLK_TCK)" '{ printf "%.2f\n", ($14 + $15) / hz }' /proc/$PID/stat; }

wait_for '^part:Neck '
WID=$(xdotool search --name '^beastmaster$' | head -1)
[ -n "$WID" ] || fail "no window titled beastmaster"
# The window says who it is: the class the desktop entry names, and the application icon.
xprop -id "$WID" WM_CLASS | grep -q '"beastmaster", "beastmaster"' || fail "the window's WM_CLASS is not beastmaster"
xprop -id "$WID" -notype -f _NET_WM_ICON 32c ' $0 x $1' _NET_WM_ICON | grep -q ' 256 x 256$' || fail "the window has no 256 x 256 icon"
wait_for '^status ok opened '
# Once the creature settles the action panel says what plausibility advice it has (one line).
wait_for '^advice '

# Choose the eagle's head in the Head selector: it arrives sized to the dog's neck.
click $(centre combo:Head)
wait_for '^item:Head:eagle '
click $(centre item:Head:eagle)
wait_for '^status ok Head: Golden eagle, sized [0-9.]+x to fit the Neck'

# A click selects the part alone; Shift-click a second, Connect.
click $(centre part:Neck)
wait_for '^status ok selected Neck: Dog\. Double-click selects its group'
wait_for '^selection Neck$'
with_key shift $(centre part:Chest)
wait_for '^status ok selected Neck: Dog, then Chest: Dog'
wait_for '^selection Neck \| Chest$'
click $(centre button:Connect)
wait_for '^status ok connected Neck to Chest'
wait_for '^selection Neck$'  # the part that deformed stays selected, alone

# A Shift-click on nothing keeps the selection; a plain one clears it and says so. The view's
# corner is empty (the creature is framed in its middle).
read -r VX VY < <(awk '$1 == "view" { print $2 + 12, $3 + 12 }' "$BM_EDITOR_LAYOUT")
with_key shift $VX $VY
wait_for '^status ok nothing under the cursor: the selection is kept'
wait_for '^selection Neck$'
click $VX $VY
wait_for '^status ok selection cleared \(1 part\)'
wait_for '^selection$'
# The part under the pointer is highlighted, and nothing over empty space.
xdotool mousemove --window "$WID" $(centre part:Head); sleep 0.4
wait_for '^hover Head$'
xdotool mousemove --window "$WID" $VX $VY; sleep 0.4
wait_for '^hover none$'

# A double-click selects the whole connected group (the neck and the chest, not the loose head).
double_click $(centre part:Neck)
wait_for '^selection group:Neck\+Chest$'
wait_for '^status ok selected the group of Neck: Dog \(Neck and Chest\)'

# Drag the gizmo's X handle 80 pixels to the right: the group moves.
wait_for '^gizmo:X '
read -r GX GY < <(centre gizmo:X)
xdotool mousemove --window "$WID" $GX $GY; sleep 0.3
xdotool mousedown 1; sleep 0.3
for dx in 20 40 60 80; do xdotool mousemove --window "$WID" $((GX + dx)) $GY; sleep 0.2; done
xdotool mouseup 1; sleep 0.5
wait_for '^status ok move Neck: Dog and 1 connected$'
wait_for '^undo 3$'

keys ctrl z
wait_for '^status ok undid move Neck: Dog and 1 connected'
keys ctrl y
wait_for '^status ok redid move Neck: Dog and 1 connected'

# The outliner: click the head's row, Ctrl-click the neck's (adds), Connect.
wait_for '^outliner:Head '
click $(centre outliner:Head)
wait_for '^selection Head$'
with_key ctrl $(centre outliner:Neck)
wait_for '^selection Head \| Neck$'
keys c
wait_for '^status ok connected Head to Neck'
wait_for '^undo 4$'

# Shift-drag on the neck itself: it alone moves (the chest stays), its connections re-run.
read -r NX NY < <(centre part:Neck)
xdotool mousemove --window "$WID" $NX $NY; sleep 0.3
xdotool keydown shift; sleep 0.2
xdotool mousedown 1; sleep 0.3
for dy in 6 12 18 24 30; do xdotool mousemove --window "$WID" $NX $((NY - dy)); sleep 0.2; done
xdotool mouseup 1; sleep 0.3
xdotool keyup shift; sleep 0.3
wait_for '^status ok move Neck: Dog$'
wait_for '^undo 5$'

# Idle, the editor draws nothing and so uses next to no CPU (it drew every frame before: 45-80%
# of a core with the griffin open under llvmpipe). The pointer rests outside the window.
xdotool mousemove 0 0; sleep 1
C0=$(cpu_seconds); sleep 3; C1=$(cpu_seconds)
python3 -c "import sys; used = $C1 - $C0; print('idle: %.2f CPU seconds in 3 s' % used); sys.exit(0 if used <= 0.3 else 1)" ||
  fail "an idle editor used more than 0.3 CPU seconds in 3 s ($C0 -> $C1)"

# Quitting with unsaved changes asks; its Enter is the safe answer: nothing written, nothing lost.
keys ctrl q
wait_for '^answer:Cancel '
keys Return
for ((i = 0; i < 20; i++)); do grep -q '^answer:' "$BM_EDITOR_LAYOUT" || break; sleep 0.1; done
grep -q '^answer:' "$BM_EDITOR_LAYOUT" && fail "Enter did not close the quit question"
kill -0 $PID 2>/dev/null || fail "Enter in the quit question quit"
cmp -s "$DOC" "$OUT/as_written.json" || fail "Enter in the quit question wrote the document"
wait_for '^undo 5$'

keys ctrl s
wait_for '^status ok saved '

# Reopen it from the Open dialog's listing of the document's folder, then Export > OBJ (Enter
# takes the suggested path beside the document).
keys ctrl o
wait_for '^file:creature.beast.json '
click $(centre file:creature.beast.json)
click $(centre dialog:ok)
wait_for '^status ok opened .*creature.beast.json'
wait_for '^undo 0$'
# With a document open the Open dialog starts beside it, and the examples are one click away.
keys ctrl o
wait_for '^place:Examples '
click $(centre place:Examples)
wait_for '^file:three_parts.beast.json '
keys Escape
for ((i = 0; i < 20; i++)); do grep -q '^dialog:path ' "$BM_EDITOR_LAYOUT" || break; sleep 0.1; done
click $(centre menu:Export)
wait_for '^menu:Export:OBJ '
click $(centre menu:Export:OBJ)
wait_for '^dialog:path '
keys Return
wait_for '^status ok exported .*creature.obj'
# Export > OBJ again, with the options the command line has: a new name typed over the selected
# one, the smooth surface at one level, Z up, millimetres, normals.
click $(centre menu:Export)
wait_for '^menu:Export:OBJ '
click $(centre menu:Export:OBJ)
wait_for '^export:smooth:1 '
xdotool type --delay 60 creature_smooth; sleep 0.3
click $(centre export:smooth:1)
click $(centre export:up:1)
click $(centre export:units:2)
click $(centre export:normals)
click $(centre dialog:ok)
wait_for '^status ok exported .*creature_smooth.obj'
# Export > glb as one merged mesh.
click $(centre menu:Export)
wait_for '^menu:Export:glb '
click $(centre menu:Export:glb)
wait_for '^export:merged '
click $(centre export:merged)
click $(centre dialog:ok)
wait_for '^status ok exported .*creature.glb'
# Export > Rigged glb with Rigify's joint names (issue 14).
click $(centre menu:Export)
wait_for '^menu:Export:Rig '
click $(centre menu:Export:Rig)
wait_for '^export:rignames:1 '
click $(centre export:rignames:1)
click $(centre dialog:ok)
wait_for '^status ok exported .*creature_rig.glb'
# A typed "~/" is the home folder: Export > Screenshot to ~/typed (the extension added), with the
# default options (clay, fitted to the creature, 1600 on the longer side).
click $(centre menu:Export)
wait_for '^menu:Export:Screenshot '
click $(centre menu:Export:Screenshot)
wait_for '^dialog:path '
keys ctrl a
xdotool type --delay 60 '~/typed'; sleep 0.4
keys Return
wait_for '^status ok wrote ~/typed.png \(([0-9]+x1600|1600x[0-9]+), '
[ -s "$HOME/typed.png" ] || fail "the screenshot typed as ~/typed is not in the home folder"
keys ctrl q
for ((i = 0; i < 100; i++)); do kill -0 $PID 2>/dev/null || break; sleep 0.1; done
kill -0 $PID 2>/dev/null && fail "the editor did not quit on Ctrl+Q"
wait $PID || fail "the editor exited with an error"
trap - EXIT

python3 - "$DOC" <<'PY' || fail "the saved document is not what the session made"
import json, sys
d = json.load(open(sys.argv[1]))
parts = {p["slot"]: p for p in d["parts"]}
assert set(parts) == {"Chest", "Neck", "Head"}, parts.keys()
assert parts["Head"]["animal"] == "eagle"
# The eagle's neck ring is far narrower than the dog's: size matching scaled the head up.
assert parts["Head"].get("scale", 1) > 1.5, "the eagle head was not sized to the dog's neck: %r" % parts["Head"]
assert {"out": "Neck", "in": "Chest"} in d["connections"], d["connections"]
assert {"out": "Head", "in": "Neck"} in d["connections"], d["connections"]  # chosen in the outliner
moved = parts["Chest"].get("translate", [0, 0, 0])
assert abs(moved[0]) > 0.01, "the gizmo drag did not move the chest with its group: %r" % moved
neck = parts["Neck"]["translate"]
# The gizmo moved both; the Shift-drag then lifted the neck alone, up the screen, away from the
# chest's translate + (0, 0.04, 0.12) it started at.
offset = [neck[i] - moved[i] for i in range(3)]
assert offset[1] > 0.04 + 0.005, "the Shift-drag did not lift the neck on its own: %r %r" % (neck, moved)
assert sum((offset[i] - [0, 0.04, 0.12][i]) ** 2 for i in range(3)) > 0.01 ** 2, "the neck moved with the chest: %r" % offset
print("saved document OK:", len(parts), "parts,", len(d["connections"]), "connection(s), moved x by %.3f m" % moved[0])
PY
[ -s "$OUT/window.png" ] || fail "no window screenshot"
python3 - "$HOME/typed.png" <<'PY' || fail "Export > Screenshot did not write a PNG 1600 on its longer side"
import struct, sys
head = open(sys.argv[1], "rb").read(24)
assert head[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
w, h = struct.unpack(">II", head[16:24])
assert max(w, h) == 1600 and min(w, h) < 1600, (w, h)
print("screenshot OK: %dx%d" % (w, h))
PY
grep -q '^f ' "$OUT/creature.obj" || fail "the OBJ export has no faces"
grep -q '"JOINTS_0"' "$OUT/creature_rig.glb" && grep -q '"spine.001"' "$OUT/creature_rig.glb" ||
  fail "the rigged glb has no skin weights or no Rigify names"
grep -q '^newmtl Neck' "$OUT/creature.mtl" || fail "the OBJ export has no material library with the parts"
python3 - "$OUT" <<'PY' || fail "the exports with the dialog's options are not what was asked for"
import json, struct, sys
out = sys.argv[1]
def obj(name):
    lines = open(out + "/" + name).read().splitlines()
    return lines, [l for l in lines if l.startswith("f ")]
cage, cage_faces = obj("creature.obj")
smooth, smooth_faces = obj("creature_smooth.obj")
assert "millimetres, +Z up" in smooth[0] and "after 1 Catmull-Clark level" in smooth[0], smooth[0]
assert len(smooth_faces) == 4 * len(cage_faces), (len(smooth_faces), len(cage_faces))
assert sum(l.startswith("vn ") for l in smooth) == sum(l.startswith("v ") for l in smooth)
assert not any(l.startswith("vn ") for l in cage), "the default OBJ has no normals"
assert [l[2:] for l in smooth if l.startswith("o ")] == ["Head", "Neck", "Chest"], [l for l in smooth if l.startswith("o ")]
# Heights: the smooth OBJ stands on Z in millimetres, the cage on Y in metres.
zs = [float(l.split()[3]) for l in smooth if l.startswith("v ")]
ys = [float(l.split()[2]) for l in cage if l.startswith("v ")]
assert 500 < (max(zs) - min(zs)) / (max(ys) - min(ys)) < 1500, (max(zs) - min(zs), max(ys) - min(ys))
data = open(out + "/creature.glb", "rb").read()
length = struct.unpack_from("<I", data, 12)[0]
gltf = json.loads(data[20:20 + length])
assert len(gltf["nodes"]) == 1 and gltf["nodes"][0]["name"] == "merged", gltf["nodes"]
assert [p["material"] for p in gltf["meshes"][0]["primitives"]] == [0, 1, 2]
assert all("TEXCOORD_0" in p["attributes"] and "NORMAL" in p["attributes"] for p in gltf["meshes"][0]["primitives"])
print("exports OK: smooth OBJ %d quads (cage %d), Z up in mm with normals; merged glb with %d primitives"
      % (len(smooth_faces), len(cage_faces), len(gltf["meshes"][0]["primitives"])))
PY
grep -qE '^frame time: median [0-9.]+ ms, p95 [0-9.]+ ms, max [0-9.]+ ms' "$OUT/stdout.txt" || fail "--frame-times printed no median, p95 and max"
cat "$OUT/stdout.txt"
echo "gui_test: OK (window screenshot: $OUT/window.png)"
