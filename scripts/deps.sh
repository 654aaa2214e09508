#!/usr/bin/env bash
# Installs the Debian packages beastmaster needs, when they are missing.
# usage: scripts/deps.sh build|test
# As root it runs apt-get; otherwise it prints the exact apt line to run and fails.
# `test` also installs the outside checkers the tests run (they fail, not skip, without them):
# the Khronos glTF validator from npm into tests/tools, assimp, the desktop-entry and AppStream
# validators, Blender (its own importers read our exports back), and clang for the sanitizer
# build and the fuzzers (docs/robustness.md).
set -euo pipefail

build_pkgs=(build-essential cmake pkg-config
  libglfw3-dev libimgui-dev libglm-dev libopenmesh-dev libeigen3-dev libembree-dev libtinygltf-dev
  nlohmann-json3-dev catch2 libstb-dev libepoxy-dev libegl-dev libegl1 libgl1-mesa-dri libsystemd-dev
  fonts-dejavu-core)  # the labels of turnaround sheets (io/font_file.h), read at run time
# The file dialog tests: a private session bus and a fake portal in GLib's D-Bus (dbus-daemon,
# python3-gi), xdg-user-dir to check our reading of user-dirs.dirs, and a real zenity window.
test_pkgs=(xvfb xauth xdotool x11-utils imagemagick assimp-utils clang libclang-rt-14-dev desktop-file-utils appstream
  dbus-daemon python3-gi gir1.2-glib-2.0 xdg-user-dirs zenity
  blender python3-numpy)  # Blender's own importers read our exports back (its glTF importer needs NumPy)

mode=${1:-build}
want=("${build_pkgs[@]}")
if [ "$mode" = test ]; then
  want+=("${test_pkgs[@]}")
  # Any Node.js with npm will do (this machine's image may bring its own); else Debian's.
  command -v npm >/dev/null || want+=(nodejs npm)
fi

missing=()
for p in "${want[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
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
fi

# The Khronos glTF validator for the export tests, pinned by tests/tools/package-lock.json.
tools="$(cd "$(dirname "$0")/.." && pwd)/tests/tools"
if [ "$mode" = test ] && [ ! -d "$tools/node_modules/gltf-validator" ]; then
  if ! npm ci --prefix "$tools" --no-audit --no-fund >/dev/null; then
    echo "beastmaster: 'npm ci --prefix tests/tools' failed; the glTF validator tests need it" >&2
    exit 1
  fi
fi
exit 0
