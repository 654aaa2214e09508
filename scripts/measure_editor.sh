#!/usr/bin/env bash
# Measures the editor as docs/performance.md reports it: with the griffin example open (17 parts,
# 16 connections) in a 1400 x 860 window under Xvfb (Mesa llvmpipe, software GL), the CPU an idle
# editor uses over 10 s (from /proc/PID/stat), then the frame times (--frame-times: median, p95,
# max) of sessions that only drag: the chest's whole group by the gizmo (a rigid drag), the left
# upper arm on its own with Shift (live re-connection), and one that moves the pointer over the
# view (hover frames). Needs the release build
# (scripts/build.sh), xvfb-run and xdotool (scripts/deps.sh test).
# usage: scripts/measure_editor.sh [EXE]   (default build/app/beastmaster)
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
bin=$(realpath "${1:-build/app/beastmaster}")
[ -x "$bin" ] || { echo "measure_editor: build first (scripts/build.sh)" >&2; exit 1; }
if [ -z "${DISPLAY:-}" ]; then  # run again inside a virtual screen larger than the window
  exec xvfb-run -a -s '-screen 0 1600x900x24' "$0" "$bin"
fi
tmp=$(mktemp -d)
trap 'kill $pid 2>/dev/null || true; rm -rf "$tmp"' EXIT
export HOME=$tmp/home XDG_CONFIG_HOME=$tmp/config XDG_STATE_HOME=$tmp/state BM_EDITOR_LAYOUT=$tmp/layout.txt
export BEASTMASTER_LIBRARY=$repo/assets/animals BM_NATIVE_DIALOGS=0
mkdir -p "$HOME"
layout() { cat "$BM_EDITOR_LAYOUT" 2>/dev/null || true; }
centre() { layout | awk -v n="$1" '$1 == n { printf "%d %d\n", $2 + $4 / 2, $3 + $5 / 2 }'; }
wait_for() {
  for ((i = 0; i < 600; i++)); do
    layout | grep -qE "$1" && return 0
    kill -0 $pid 2>/dev/null || { echo "measure_editor: the editor exited" >&2; exit 1; }
    sleep 0.1
  done
  echo "measure_editor: timed out waiting for '$1'" >&2; layout >&2; exit 1
}
start() {  # start [OPTIONS]: the editor on the griffin, once its parts are shown
  "$bin" "$repo/assets/examples/griffin.beast.json" "$@" > "$tmp/stdout.txt" 2>&1 &
  pid=$!
  wait_for '^part:LtUpperArm '
  sleep 3  # the smooth surface and the picker settle
  wid=$(xdotool search --name '^beastmaster$' | head -1)
}
quit() {
  xdotool mousemove --window "$wid" 5 5; sleep 0.3
  xdotool keydown ctrl key q keyup ctrl
  wait $pid || true
}
drag() {  # drag X Y DX DY STEPS: the left button held from (X, Y), moved by (DX, DY) per step
  xdotool mousemove --window "$wid" $1 $2; sleep 0.3
  xdotool mousedown 1; sleep 0.2
  for ((k = 1; k <= $5; k++)); do
    local s=$(( (k / 20) % 2 == 0 ? 1 : -1 ))  # back and forth, staying near the start
    xdotool mousemove --window "$wid" $(( $1 + s * $3 * (k % 20) )) $(( $2 + s * $4 * (k % 20) ))
    sleep 0.05
  done
  xdotool mouseup 1; sleep 1
}

start
xdotool mousemove --window "$wid" 5 5; sleep 2
tick=$(getconf CLK_TCK)
read -r u0 s0 < <(awk '{ print $14, $15 }' /proc/$pid/stat)
sleep 10
read -r u1 s1 < <(awk '{ print $14, $15 }' /proc/$pid/stat)
awk -v a=$((u1 - u0 + s1 - s0)) -v hz=$tick 'BEGIN { printf "idle, griffin open: %.2f CPU seconds in 10 s (%.1f%% of a core)\n", a / hz, 10 * a / hz }'
quit

start --frame-times
xdotool mousemove --window "$wid" $(centre part:Chest); sleep 0.3
xdotool click --repeat 2 --delay 90 1; sleep 1  # the chest's whole group
wait_for '^gizmo:X '
read -r gx gy < <(centre gizmo:X)
drag $gx $gy 4 0 80
quit
echo "rigid drag of the whole griffin (gizmo): $(grep '^frame time' "$tmp/stdout.txt")"

start --frame-times
read -r ax ay < <(centre part:LtUpperArm)
xdotool keydown shift; sleep 0.2
drag $ax $ay 0 -2 80
xdotool keyup shift
quit
echo "Shift-drag of the left upper arm (live re-connection): $(grep '^frame time' "$tmp/stdout.txt")"

start --frame-times
read -r vx vy < <(layout | awk '$1 == "view" { print $2 + 40, $3 + $5 / 2 }')
for ((k = 0; k < 100; k++)); do xdotool mousemove --window "$wid" $((vx + (k % 40) * 10)) $vy; sleep 0.05; done
quit
echo "the pointer moving over the view: $(grep '^frame time' "$tmp/stdout.txt")"
