#!/usr/bin/env bash
# File > Import animal in the real editor window (issue 16 item 6), driven by xdotool as the other
# window tests are: a file that is no model gives the reader's error in the window and writes
# nothing; then a dog exported with `assemble --rig` is picked in the file dialog, its elbow cut
# moved one edge loop towards the hand, a joint given another slot, a taken id refused, a new one
# typed, and the animal
# written; it is then in the part selectors and From a whole animal without a restart, and a part
# of it goes on the creature. The written folder must be byte for byte what the command line's
# import writes with a mapping file saying the same (its "cuts" and "joints"), and not
# what it writes without it. Leaves a screenshot of the import window in OUT/import_window.png.
# usage: gui_import_test.sh BEASTMASTER_EXE SOURCE_DIR [OUT_DIR]
set -euo pipefail
EXE=$1
SRC=$2
OUT=${3:-$(mktemp -d)}
TEST=gui_import_test
# shellcheck source=tests/app/gui_lib.sh
source "$(dirname "$0")/gui_lib.sh"
gui_setup dog
DOC=$OUT/dog.beast.json
gui_whole_animal dog "$DOC"
# The model: the dog as the rig export writes it, beside the document (where Import starts).
"$EXE" new dog --out "$OUT/export.beast.json" > /dev/null
"$EXE" assemble "$OUT/export.beast.json" --rig "$OUT/dog_rig.glb" > /dev/null
echo "not a model" > "$OUT/broken.glb"
USERLIB=$HOME/.local/share/beastmaster/animals
# Ctrl+A held for a second: ImGui 1.86 reads keys once a frame, and a frame drawing the import
# window under a software renderer can take longer than keys' press.
select_all() { xdotool keydown ctrl; sleep 0.2; xdotool keydown a; sleep 1; xdotool keyup a; sleep 0.2; xdotool keyup ctrl; sleep 0.4; }

gui_start "$DOC"

# A file that is no glTF: the window says why, and Cancel leaves nothing written.
keys ctrl i
wait_for '^file:broken.glb '
click $(centre file:broken.glb)
click $(centre dialog:ok)
wait_for '^import:failed '
click $(centre import:cancel)
wait_for '^status ok Import: cancelled, nothing written'
[ -e "$USERLIB" ] && fail "a failed import wrote into the user library"

# The dog: File > Import animal..., picked in the dialog's listing.
click $(centre menu:File)
wait_for '^menu:File:Import '
click $(centre menu:File:Import)
wait_for '^file:dog_rig.glb '
click $(centre file:dog_rig.glb)
click $(centre dialog:ok)
wait_for '^import:ready ' 60
wait_for '^import:cutat:LtForearm:0 '
wait_for '^import:loop:LtForearm '
wait_for '^import:slot:LtForearm '
# The elbow one loop towards the hand: imported again with it.
click $(centre import:cut+:LtForearm)
wait_for '^import:cutat:LtForearm:1 ' 60
wait_for '^import:ready ' 60
# The left elbow's helper joint given to the upper arm: imported again with it (the right one
# keeps its slot, so the window now says the model is not symmetric).
click $(centre import:slot:LtForearm)
wait_for '^import:joint:LtForearm_Radius_Half '
click $(centre import:joint:LtForearm_Radius_Half)
wait_for '^import:jointslot:LtForearm_Radius_Half:LtUpperArm '
click $(centre import:jointslot:LtForearm_Radius_Half:LtUpperArm)
wait_for '^import:override:LtForearm_Radius_Half:LtUpperArm ' 60
wait_for '^import:ready ' 60
# "dog" is taken: refused before anything runs; a new id is free.
click $(centre import:id)
select_all
xdotool type --delay 60 dog; sleep 0.4
wait_for '^import:idbad '
select_all
xdotool type --delay 60 mydog; sleep 0.4
wait_for '^import:idok '
wait_for '^import:ready ' 60
keys F12
wait_for '^status ok wrote .*beastmaster-window-.*\.png'
for f in "$HOME"/Documents/beastmaster-window-*.png; do cp "$f" "$OUT/import_window.png"; done  # a fresh home: one
click $(centre import:write)
wait_for '^status ok imported mydog into .*: it is in the part selectors' 60

# No restart: the new animal is in the head's selector and From a whole animal.
click $(centre combo:Head)
wait_for '^item:Head:mydog '
click $(centre item:Head:mydog)
wait_for '^status ok .*mydog'
click $(centre combo:whole)
wait_for '^whole:mydog '
keys Escape
keys ctrl s
wait_for '^status ok saved '
gui_quit

python3 - "$DOC" <<'PY' || fail "the saved document does not have the imported animal's head"
import json, sys
d = json.load(open(sys.argv[1]))
parts = {p["slot"]: p["animal"] for p in d["parts"]}
assert parts["Head"] == "mydog", parts
print("saved document OK: the head is the imported animal's")
PY
[ -f "$USERLIB/mydog/animal.json" ] || fail "no animal written into $USERLIB/mydog"
"$EXE" validate "$USERLIB/mydog" > "$OUT/validate.txt" 2>&1 || fail "validate refuses the written animal: $(cat "$OUT/validate.txt")"
# The command line with the same cut in a mapping file writes the same bytes; without it, not.
cat > "$OUT/map.json" <<'JSON'
{"format": "beastmaster-import-map", "version": 1,
 "joints": {"LtForearm_Radius_Half": "LtUpperArm"}, "cuts": {"LtForearm": 1}}
JSON
"$EXE" import "$OUT/dog_rig.glb" --id mydog --map "$OUT/map.json" --out "$OUT/cli" > /dev/null
"$EXE" import "$OUT/dog_rig.glb" --id mydog --out "$OUT/cli_plain" > /dev/null
diff -r "$USERLIB/mydog" "$OUT/cli/mydog" > /dev/null || fail "the editor's animal differs from the command line's with the same cut and joint"
diff -r "$USERLIB/mydog" "$OUT/cli_plain/mydog" > /dev/null && fail "the moved cut changed nothing"
cmp -s "$USERLIB/mydog/LtForearm.glb" "$OUT/cli_plain/mydog/LtForearm.glb" && fail "the forearm did not change with its cut"
[ -s "$OUT/import_window.png" ] || fail "no screenshot of the import window"
echo "gui_import_test: OK (import window screenshot: $OUT/import_window.png)"
