#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, the "sanitize" preset: clang, ASan + UBSan) and runs
# each for SECONDS with libFuzzer seed SEED, two at a time (the machine has 2 cores), starting
# from the seed corpora (shipped files) and the committed regression inputs.
# usage: scripts/fuzz.sh [SECONDS [SEED [TARGET...]]]    (default: 45 seconds, seed 1, all)
# Leaves build-sanitize/fuzz/<target>/{corpus/,log,crash-*}; exits 1 when any target found a
# crash, a leak, a sanitizer report or an input slower than its timeout, and names the input.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-45}
seed=${2:-1}
shift $(( $# < 2 ? $# : 2 ))
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(fuzz_document fuzz_sidecar fuzz_animal_file fuzz_specimen fuzz_part_gltf fuzz_evaluate fuzz_part_evaluate)
jobs=${BM_FUZZ_JOBS:-2}  # one fuzzer per core
# An input slower than this is a finding (a hang or a blow-up): the slowest seed, a whole fixture
# creature evaluated under the sanitizers, takes under a second.
timeout_s=${BM_FUZZ_TIMEOUT:-20}
# A process above this is a finding too: the largest legal input needs under 500 MB.
rss_mb=${BM_FUZZ_RSS_MB:-2048}

command -v clang++ >/dev/null || { echo "beastmaster: clang++ is missing; run scripts/deps.sh test" >&2; exit 1; }
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake --preset sanitize "${launcher[@]}" >/dev/null
cmake --build --preset fuzz >/dev/null

build=build-sanitize
run_one() {
  local t=$1 out=$build/fuzz/$1
  mkdir -p "$out/corpus"
  rm -f "$out"/crash-* "$out"/leak-* "$out"/timeout-* "$out"/oom-* "$out"/slow-unit-*
  # Dictionaries of the formats' words (tests/fuzz/*.dict); the end-to-end targets read a
  # document and a part glTF.
  local words=${t#fuzz_} dict=()
  [ "$words" = evaluate ] && words=document
  [ "$words" = part_evaluate ] && words=part_gltf
  [ -f "tests/fuzz/$words.dict" ] && dict=(-dict="tests/fuzz/$words.dict")
  # New inputs go to corpus/ (kept between runs); the seeds are read only.
  if "$build/tests/fuzz/$t" -seed="$seed" -max_total_time="$seconds" -timeout="$timeout_s" -rss_limit_mb="$rss_mb" \
      -print_final_stats=1 -artifact_prefix="$out/" "${dict[@]}" "$out/corpus" "$build/tests/fuzz/seeds/$t" \
      >"$out/log" 2>&1; then
    status=ok
  else
    status=FAILED
  fi
  local execs secs
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/log" | tail -1)
  secs=$(sed -n 's/^stat::total_time_in_seconds: *//p' "$out/log" | tail -1)  # not printed by every version
  printf 'fuzz: %-17s %-6s %9s executions in %ss (seed %s)\n' "$t" "$status" "${execs:-?}" "${secs:-$seconds}" "$seed"
  if [ "$status" != ok ]; then
    ls "$out"/crash-* "$out"/leak-* "$out"/timeout-* "$out"/oom-* 2>/dev/null | sed 's/^/  finding: /' || true
    grep -m3 -E "ERROR: |SUMMARY: |bm fuzz:|runtime error" "$out/log" | sed 's/^/  /' || true
    echo "  log: $out/log (reproduce: $build/tests/fuzz/$t FILE)"
    return 1
  fi
}

failed=0
running=0
for t in "${targets[@]}"; do
  run_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || failed=1
    running=$((running - 1))
  fi
done
while [ "$running" -gt 0 ]; do
  wait -n || failed=1
  running=$((running - 1))
done
if [ "$failed" -ne 0 ]; then
  echo "fuzz: a target found a problem (docs/robustness.md says what to do with it)" >&2
  exit 1
fi
echo "fuzz: ${#targets[@]} target(s), no crash, leak, timeout or sanitizer report"
