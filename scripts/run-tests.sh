#!/usr/bin/env bash
# Every test, from a fresh clone: install what the build and tests need, build, and run ctest.
# Pass ctest options to run a subset, e.g. `scripts/run-tests.sh -L unit`.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset release
cmake --build --preset release
ctest --preset release "$@"
