#!/usr/bin/env bash
# Configures and builds beastmaster into build/ (Release with debug info).
# With CI=true every warning is an error (the code builds clean; CI keeps it so).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
# ccache, when installed, makes rebuilds of a fresh clone or a second checkout cheap.
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
werror=OFF
[ "${CI:-}" = true ] && werror=ON
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBM_WERROR="$werror" "${launcher[@]}" "$@" >/dev/null
cmake --build build -j"$jobs"
