#!/usr/bin/env bash
# Makes the application icon (app/desktop/beastmaster.png) from the program's own render: the
# horse's side silhouette, trimmed, on a rounded paper-coloured tile. Needs a built beastmaster
# and ImageMagick; the icon is committed, so a build does not need either.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/app/beastmaster}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$exe" render assets/animals/horse --png "$tmp/shape.png" --size 1024x1024 --silhouette --transparent --view side >/dev/null
# Thickened before it is shrunk, so that the legs still show at launcher sizes (48 px).
convert "$tmp/shape.png" -trim +repage -morphology Dilate Disk:10 -resize 210x210 -background none -gravity center \
  -extent 226x226 "$tmp/fit.png"
convert -size 256x256 xc:none -fill '#efe6d4' -draw 'roundrectangle 8,8 247,247 44,44' "$tmp/tile.png"
convert "$tmp/tile.png" "$tmp/fit.png" -gravity center -composite -strip app/desktop/beastmaster.png
echo "wrote app/desktop/beastmaster.png"
