#!/usr/bin/env bash
# Re-renders the posed pictures of the examples (issue 14): for each example creature,
# docs/examples/<name>-posed.png is a row of three-quarter clay views, one per one-click pose the
# creature has (walk, run, rear up, wings spread, wings folded; engine/rig/pose_presets.h), each
# labelled, as `beastmaster render --pose NAME` draws them. The rest-pose pictures stay
# scripts/make_gallery.sh's. Needs the release build (scripts/build.sh) and ImageMagick's convert.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/app/beastmaster
tmp=$(mktemp -d)
# The label font: DejaVu Sans (fonts-dejavu-core), as the turnaround sheets use.
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
trap 'rm -rf "$tmp"' EXIT
# A gait or a rise seen from the side and a little in front, where the legs read (not hidden by
# wings, as from the three-quarter view); wings from the front right and higher up, so their span
# shows rather than their edge.
view_of() {  # POSE
  case "$1" in
    wings-spread | wings-folded) echo --view three-quarter --pitch 35 ;;
    *) echo --yaw -75 --pitch 8 ;;
  esac
}
for doc in assets/examples/*.beast.json; do
  name=$(basename "$doc" .beast.json)
  # The poses this creature has: render refuses the others and names the ones it has.
  poses=$("$bin" render "$doc" --png "$tmp/probe.png" --pose wings-spread,rear-up 2>&1 >/dev/null |
    sed -n 's/.*(its poses: \(.*\))$/\1/p' | tr -d ',' || true)
  [ -n "$poses" ] || poses="walk run rear-up wings-spread wings-folded"
  frames=()
  for pose in $poses; do
    # shellcheck disable=SC2046  # the view's options are words
    "$bin" render "$doc" --png "$tmp/$pose.png" --pose "$pose" $(view_of "$pose") --size 640x480 >/dev/null
    convert "$tmp/$pose.png" -font "$font" -gravity northwest -fill '#333333' -pointsize 26 -annotate +18+14 "$pose" "$tmp/$pose-l.png"
    frames+=("$tmp/$pose-l.png")
  done
  convert "${frames[@]}" +append -strip "docs/examples/$name-posed.png"
  echo "wrote docs/examples/$name-posed.png ($poses)"
done
