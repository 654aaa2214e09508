#!/usr/bin/env bash
# Set-up command 2: installs what is missing, builds, and runs every test.
set -euo pipefail
cd "$(dirname "$0")"
scripts/deps.sh test
scripts/build.sh
cd build
# Window tests need an X server: with none, the whole run goes under Xvfb.
if [ -z "${DISPLAY:-}" ]; then
  exec xvfb-run -a -s '-screen 0 1600x900x24' ctest --output-on-failure -j2
fi
exec ctest --output-on-failure -j2
