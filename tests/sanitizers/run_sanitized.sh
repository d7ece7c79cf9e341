#!/usr/bin/env bash
# Builds the threaded tests with a sanitizer (the tsan or asan preset, build/<preset>) and runs them; exits non-zero
# on any report. docs/testing.md says what each covers and why libddsc's reports are suppressed under TSan.
#
#   tests/sanitizers/run_sanitized.sh tsan|asan
set -euo pipefail
cd "$(dirname "$0")/../.."

preset="${1:-}"
if [[ "$preset" != tsan && "$preset" != asan ]]; then
  echo "run_sanitized: give tsan or asan, not '$preset'" >&2
  exit 2
fi
mkdir -p "build/$preset"
log="build/$preset/sanitized-build.log"
timeout 300 cmake --preset "$preset" > "$log" 2>&1 && timeout 1200 cmake --build --preset "$preset" -j2 >> "$log" 2>&1 || {
  tail -n 40 "$log" >&2
  echo "run_sanitized: the $preset build failed (log: $log)" >&2
  exit 1
}
timeout 600 ctest --preset "$preset"
