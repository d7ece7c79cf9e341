#!/usr/bin/env bash
# The main job, from a fresh clone: install what the build needs, build, then teach the paper's second experiment
# (pick-and-place) to the simulated robot on the Bullet virtual platform, in the default world
# (sim/worlds/fig4.yaml), reproduce it, trace the attraction basins, and draw the figures.
#
#   out/main/result.json     the learning curve per object size, rounds to correction-free, counts
#   out/main/run-data.json   trajectories, place cells, contexts, corrections, basins
#   out/main/figures/        fig5_learning.png, fig6_reproduction.png, fig7_basins.png (docs/figures.md)
#
# Extra arguments go to leash_sil (e.g. --seed 3, --max-rounds 40). The exit status is 0 when the run and the
# figures completed, whether or not the task was learned: the result says which (LEARNED / NOT LEARNED).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset release
cmake --build --preset release

out=out/main
status=0
./build/release/sim/apps/leash_sil --scenario pick-and-place --out "$out" --basins "$@" || status=$?
# 0: learned and reproduced without a correction; 1: not (yet) learned; anything else: the run itself failed.
if [ "$status" -gt 1 ]; then exit "$status"; fi
/usr/bin/python3 host/plots/leash_plot.py "$out/run-data.json" --out "$out/figures"
echo "run-main: result in $out/result.json, figures in $out/figures"
