#!/usr/bin/env bash
# Builds the ASan + UBSan configuration (CMakePresets.json "sanitize": clang, -O1, assertions on)
# into build-sanitize/ and runs its tests: engine, io, the editor model, and one replay of every
# fuzz seed and regression input. The builder and the rules on the shipped animals, the GL render
# and the window tests are not in it (docs/robustness.md says why).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang++ >/dev/null || { echo "beastmaster: clang++ is missing; run scripts/deps.sh test" >&2; exit 1; }
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake --preset sanitize "${launcher[@]}" >/dev/null
cmake --build --preset sanitize-tests
ctest --preset sanitize
