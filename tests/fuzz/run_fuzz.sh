#!/usr/bin/env bash
# Builds the libFuzzer targets (the clang "fuzz" preset, build/fuzz) and runs each for a bounded time; exits 1 if
# any target crashed, leaked, timed out, ran out of memory or ran nothing. docs/can/fuzzing.md explains the output.
#
#   tests/fuzz/run_fuzz.sh [seconds per target] [target...]
#
# Default: 5 seconds for every target in build/fuzz/tests/fuzz/fuzz_targets.txt (which tests/fuzz/CMakeLists.txt
# writes). Each target's corpus is kept in build/fuzz/fuzz-corpus/<target> and grows from run to run; it starts from
# the seeds write_fuzz_seeds makes. A failing input lands in build/fuzz/fuzz-artifacts/<target>/, the full libFuzzer
# output in build/fuzz/fuzz-logs/<target>.log.
set -euo pipefail
cd "$(dirname "$0")/../.."

seconds="${1:-5}"
shift || true
if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]]; then
  echo "run_fuzz: seconds per target must be a positive integer, not '$seconds'" >&2
  exit 2
fi

if ! command -v clang++-14 > /dev/null; then
  echo "run_fuzz: clang++-14 is missing; scripts/setup.sh installs it (clang-14, libclang-rt-14-dev)" >&2
  exit 1
fi
build=build/fuzz
timeout 300 cmake --preset fuzz > /dev/null
timeout 1200 cmake --build --preset fuzz -j2 > "$build/fuzz-build.log" 2>&1 || {
  tail -n 40 "$build/fuzz-build.log" >&2
  echo "run_fuzz: the fuzz build failed (log: $build/fuzz-build.log)" >&2
  exit 1
}

seeds="$build/fuzz-seeds"
rm -rf "$seeds"
timeout 60 "$(cat "$build/tests/fuzz/write_fuzz_seeds.txt")" "$seeds"
mkdir -p "$build/fuzz-corpus" "$build/fuzz-artifacts" "$build/fuzz-logs"

# ASan keeps freed memory in a quarantine (256 MB by default) to catch use after free. The targets free little per
# input (libFuzzer's copy of it; the network target a few KB more), so 16 MB still catches it, and keeps the resident
# size flat: 60 s runs peak at 77 MB instead of up to 700 MB. Set ASAN_OPTIONS to override.
export ASAN_OPTIONS="${ASAN_OPTIONS:-quarantine_size_mb=16}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"

failed=0
ran=0
printf '%-36s %8s %12s %10s %s\n' target seconds executions exec/s result
while read -r name binary seed_folder max_len; do
  if [ $# -gt 0 ] && [[ " $* " != *" $name "* ]]; then continue; fi
  ran=$((ran + 1))
  corpus="$build/fuzz-corpus/$name"
  artifacts="$build/fuzz-artifacts/$name"
  log="$build/fuzz-logs/$name.log"
  mkdir -p "$corpus" "$artifacts"
  # libFuzzer stops itself after -max_total_time; the outer timeout only catches a hang of libFuzzer itself.
  status=0
  timeout $((seconds + 60)) "$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$artifacts/" \
    "$corpus" "$seeds/$seed_folder" > "$log" 2>&1 || status=$?
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  per_second=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  result=ok
  if [ "$status" -ne 0 ]; then
    result="FAILED (exit $status)"
  elif [ -z "$executions" ] || [ "$executions" -eq 0 ]; then
    result="FAILED (ran nothing)"
  fi
  printf '%-36s %8s %12s %10s %s\n' "$name" "$seconds" "${executions:-?}" "${per_second:-?}" "$result"
  if [ "$result" != ok ]; then
    failed=$((failed + 1))
    grep -E '^(==[0-9]+==ERROR|SUMMARY|fuzz |.*runtime error|artifact_prefix|Test unit written)' "$log" | head -n 20 >&2 || true
    echo "  log: $log" >&2
  fi
done < "$build/tests/fuzz/fuzz_targets.txt"

if [ "$ran" -eq 0 ]; then
  echo "run_fuzz: no target matched: $*" >&2
  exit 2
fi
if [ "$failed" -ne 0 ]; then
  echo "run_fuzz: $failed of $ran targets failed; reproduce with <binary> <input> (docs/can/fuzzing.md)" >&2
  exit 1
fi
echo "run_fuzz: $ran targets, no crash, leak or timeout"
