#!/usr/bin/env bash
# Set-up command 2: installs what is missing, builds, and runs every test: the release build's
# tests, then the sanitizer build's (ASan + UBSan, scripts/sanitize.sh) and a short run of every
# fuzzer with a fixed seed (scripts/fuzz.sh). docs/performance.md says what each part costs.
set -euo pipefail
cd "$(dirname "$0")"
# Seconds per fuzz target in the short run, two targets at a time: 6 targets take about 2.5 min.
fuzz_seconds=${BM_FUZZ_SECONDS:-45}
fuzz_seed=1  # fixed, so a run that fails is the same run on every machine

step_start=$SECONDS
step() {  # prints how long the step before took, for docs/performance.md
  echo "test.sh: $1 took $((SECONDS - step_start)) s"
  step_start=$SECONDS
}

scripts/deps.sh test
step "installing what was missing"
scripts/build.sh
step "the release build"
# Window tests need an X server: with none, the release tests run under Xvfb.
if [ -z "${DISPLAY:-}" ]; then
  # -noreset: the window tests run one after another (two at a time) on one X server, which by
  # default resets when its last client leaves and refuses connections meanwhile ("Can't open
  # display" from xdotool in a test that started just then).
  (cd build && xvfb-run -a -s '-screen 0 1600x900x24 -noreset' ctest --output-on-failure -j2)
else
  (cd build && ctest --output-on-failure -j2)
fi
step "the release tests"
scripts/sanitize.sh
step "the sanitizer build and its tests"
scripts/fuzz.sh "$fuzz_seconds" "$fuzz_seed"
step "the fuzz run"
