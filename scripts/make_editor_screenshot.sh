#!/usr/bin/env bash
# Re-takes the README's editor picture, docs/editor.png: the editor at its default size
# (1400 x 860) with the griffin example open as an artist would have it, from the documents
# folder of a fresh home (so the status line reads "opened ~/Documents/griffin.beast.json", not
# this checkout's path), under Xvfb. Needs the release build (scripts/build.sh), xvfb-run and
# xdotool (scripts/deps.sh test).
# usage: scripts/make_editor_screenshot.sh [OUT.png]   (default docs/editor.png)
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
out=$(realpath -m "${1:-docs/editor.png}")
bin=$repo/build/app/beastmaster
[ -x "$bin" ] || { echo "make_editor_screenshot: build first (scripts/build.sh)" >&2; exit 1; }
if [ -z "${DISPLAY:-}" ]; then  # run again inside a virtual screen larger than the window
  exec xvfb-run -a -s '-screen 0 1600x900x24' "$0" "$out"
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export HOME=$tmp/home XDG_CONFIG_HOME=$tmp/config XDG_STATE_HOME=$tmp/state BM_EDITOR_LAYOUT=$tmp/layout.txt
export BEASTMASTER_LIBRARY=$repo/assets/animals BM_NATIVE_DIALOGS=0
mkdir -p "$HOME/Documents"
# The example names its animals relative to assets/examples; in the documents folder the
# installed animals are found anyway, so that line goes.
python3 - "$repo/assets/examples/griffin.beast.json" "$HOME/Documents/griffin.beast.json" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
doc.pop("library", None)
json.dump(doc, open(sys.argv[2], "w"), indent=2)
PY
"$bin" "$HOME/Documents/griffin.beast.json" --screenshot-on-exit "$out" > "$tmp/stdout.txt" 2>&1 &
pid=$!
for ((i = 0; i < 300; i++)); do
  grep -q '^status ok opened ~/Documents/griffin.beast.json' "$BM_EDITOR_LAYOUT" 2>/dev/null && break
  kill -0 $pid 2>/dev/null || { cat "$tmp/stdout.txt" >&2; exit 1; }
  sleep 0.1
done
grep -q '^status ok opened ~/Documents/griffin.beast.json' "$BM_EDITOR_LAYOUT" ||
  { echo "make_editor_screenshot: the griffin did not open" >&2; cat "$BM_EDITOR_LAYOUT" >&2; kill $pid; exit 1; }
sleep 3  # the evaluation and the smooth surface settle
wid=$(xdotool search --name '^beastmaster$' | head -1)
xdotool mousemove --window "$wid" 1000 700
sleep 0.3
xdotool key ctrl+q
wait $pid
echo "wrote $out"
