#!/usr/bin/env bash
# Re-renders the README's gallery: for each built-in animal, docs/animals/<id>.png is a side and a
# three-quarter x-ray view (skin over bones), 800 x 560 each, side by side; for each example
# creature, docs/examples/<name>.png a side x-ray view and a three-quarter clay view. Needs the release build (scripts/build.sh) and
# ImageMagick's convert.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/app/beastmaster
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
picture() {  # SOURCE OUT.png [--xray for the three-quarter view]
  "$bin" render "$1" --png "$tmp/side.png" --view side --size 800x560 --xray >/dev/null
  "$bin" render "$1" --png "$tmp/three.png" --view three-quarter --size 800x560 ${3:-} >/dev/null
  convert "$tmp/side.png" "$tmp/three.png" +append -strip "$2"
  echo "wrote $2"
}
for dir in assets/animals/*/; do
  id=$(basename "$dir")
  picture "$dir" "docs/animals/$id.png" --xray
done
for doc in assets/examples/*.beast.json; do
  name=$(basename "$doc" .beast.json)
  picture "$doc" "docs/examples/$name.png"
done
