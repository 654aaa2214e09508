#!/usr/bin/env bash
# Re-renders the README's gallery: for each built-in animal, docs/animals/<id>.png is a
# three-quarter clay view of the smooth surface (render's default, two Catmull-Clark levels) and a
# side silhouette, 800 x 560 each, side by side; for each example creature,
# docs/examples/<name>.png a side x-ray view (skin over bones) and a three-quarter clay view; and
# the griffin's turnaround sheet and three-quarter line art (docs/examples/griffin-turnaround.png,
# griffin-lineart.png), as render draws them by default. Needs the release build
# (scripts/build.sh) and ImageMagick's convert.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/app/beastmaster
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# A winged animal whose wings are its point (the bat) is seen from higher up, so its membrane
# shows rather than its edge.
three_quarter_of() {  # ID
  case "$1" in
    bat) echo --view three-quarter --pitch 45 ;;
    *) echo --view three-quarter ;;
  esac
}
animal() {  # FOLDER OUT.png
  # shellcheck disable=SC2046  # the view's options are words
  "$bin" render "$1" --png "$tmp/three.png" $(three_quarter_of "$(basename "$1")") --size 800x560 >/dev/null
  "$bin" render "$1" --png "$tmp/side.png" --view side --size 800x560 --silhouette >/dev/null
  convert "$tmp/three.png" "$tmp/side.png" +append -strip "$2"
  echo "wrote $2"
}
creature() {  # DOCUMENT OUT.png
  "$bin" render "$1" --png "$tmp/side.png" --view side --size 800x560 --xray >/dev/null
  "$bin" render "$1" --png "$tmp/three.png" --view three-quarter --size 800x560 >/dev/null
  convert "$tmp/side.png" "$tmp/three.png" +append -strip "$2"
  echo "wrote $2"
}
for dir in assets/animals/*/; do
  id=$(basename "$dir")
  animal "$dir" "docs/animals/$id.png"
done
for doc in assets/examples/*.beast.json; do
  name=$(basename "$doc" .beast.json)
  creature "$doc" "docs/examples/$name.png"
done
griffin=assets/examples/griffin.beast.json
"$bin" render "$griffin" --png docs/examples/griffin-turnaround.png --turnaround
"$bin" render "$griffin" --png docs/examples/griffin-lineart.png --lineart
