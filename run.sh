#!/usr/bin/env bash
# Set-up command 1: installs what is missing, builds, and opens the editor.
# Any arguments are passed to beastmaster (for example a creature document to open).
set -euo pipefail
cd "$(dirname "$0")"
scripts/deps.sh build
scripts/build.sh
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "beastmaster: no display here, so the editor cannot open; the headless commands work:"
  echo "  build/app/beastmaster animals"
  echo "  build/app/beastmaster validate assets/animals"
  echo "  build/app/beastmaster render assets/animals/dog --png dog.png --view side --xray"
  echo "  build/app/beastmaster help"
  exit 0
fi
exec build/app/beastmaster "$@"
