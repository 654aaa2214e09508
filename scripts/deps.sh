#!/usr/bin/env bash
# Installs the Debian packages beastmaster needs, when they are missing.
# usage: scripts/deps.sh build|test
# As root it runs apt-get; otherwise it prints the exact apt line to run and fails.
set -euo pipefail

build_pkgs=(build-essential cmake pkg-config
  libglfw3-dev libimgui-dev libglm-dev libopenmesh-dev libembree-dev libtinygltf-dev
  nlohmann-json3-dev catch2 libstb-dev libepoxy-dev libegl-dev libegl1 libgl1-mesa-dri)
test_pkgs=(xvfb xauth xdotool imagemagick)

want=("${build_pkgs[@]}")
[ "${1:-build}" = test ] && want+=("${test_pkgs[@]}")
# The Khronos glTF validator for the export tests, pinned by tests/tools/package-lock.json.
tools="$(cd "$(dirname "$0")/.." && pwd)/tests/tools"
if [ "${1:-build}" = test ] && command -v npm >/dev/null && [ ! -d "$tools/node_modules/gltf-validator" ]; then
  npm ci --prefix "$tools" --no-audit --no-fund >/dev/null || echo "beastmaster: npm ci failed; the glTF validator test will be skipped" >&2
fi

missing=()
for p in "${want[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -eq 0 ]; then
  echo "beastmaster: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "beastmaster: missing packages; run this, then try again:" >&2
  echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
  exit 1
fi
