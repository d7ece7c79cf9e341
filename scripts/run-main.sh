#!/usr/bin/env bash
# The main job, from a fresh clone: install what the build needs, build, and run the scripted teaching scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset release
cmake --build --preset release
./build/release/sim/apps/leash_scripted_teach "$@"
