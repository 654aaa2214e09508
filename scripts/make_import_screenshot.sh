#!/usr/bin/env bash
# Re-takes the README's import window picture, docs/import.png: File > Import animal on a dog
# exported with `assemble --rig` as ~/models/wolf_rig.glb in a fresh home, named "Grey wolf", its
# knee's cut moved one edge loop towards the foot and the neck's joints open, under Xvfb (driven as
# the window tests drive the editor, tests/app/gui_lib.sh). Needs the release build
# (scripts/build.sh), xvfb-run and xdotool (scripts/deps.sh test).
# usage: scripts/make_import_screenshot.sh [OUT.png]   (default docs/import.png)
set -euo pipefail
cd "$(dirname "$0")/.."
SRC=$(pwd)
picture=$(realpath -m "${1:-docs/import.png}")
EXE=$SRC/build/app/beastmaster
[ -x "$EXE" ] || { echo "make_import_screenshot: build first (scripts/build.sh)" >&2; exit 1; }
if [ -z "${DISPLAY:-}" ]; then  # run again inside a virtual screen larger than the window
  exec xvfb-run -a -s '-screen 0 1600x900x24' "$0" "$picture"
fi
OUT=$(mktemp -d)
TEST=make_import_screenshot
# shellcheck source=tests/app/gui_lib.sh
source "$SRC/tests/app/gui_lib.sh"
gui_setup dog
mkdir -p "$HOME/creatures" "$HOME/models"
DOC=$HOME/creatures/dog.beast.json
gui_whole_animal dog "$DOC"
"$EXE" new dog --out "$OUT/export.beast.json" > /dev/null
"$EXE" assemble "$OUT/export.beast.json" --rig "$HOME/models/wolf_rig.glb" > /dev/null
select_all() { xdotool keydown ctrl; sleep 0.2; xdotool keydown a; sleep 1; xdotool keyup a; sleep 0.2; xdotool keyup ctrl; sleep 0.4; }
gui_start "$DOC"
keys ctrl i
wait_for '^dialog:path '
select_all
xdotool type --delay 40 "$HOME/models/wolf_rig.glb"; sleep 0.4
keys Return
wait_for '^import:ready ' 60
click $(centre import:cut+:LtLowerLeg)
wait_for '^import:cutat:LtLowerLeg:1 ' 60
wait_for '^import:ready ' 60
click $(centre import:name)
xdotool type --delay 40 "Grey wolf"; sleep 0.4
click $(centre import:slot:Neck)
sleep 1
keys F12
wait_for '^status ok wrote .*beastmaster-window-.*\.png'
for f in "$HOME"/Documents/beastmaster-window-*.png; do cp "$f" "$picture"; done  # a fresh home: one
kill "$PID"
trap - EXIT
rm -rf "$OUT"
echo "wrote $picture"
