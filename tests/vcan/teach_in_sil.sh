#!/bin/sh
# Host side of runtime_sil_memory (runtime_round.sh): leash_sil teaches the CAN bridge's circuit (the default world,
# radius 0.6 m, seed 8) until five laps in a row need no correction, reproduces it, and saves the memory for the
# guest; then it drives one lap from that memory in a fresh run, from the start pose at standstill as the robot (and
# the bridge, seed 1) starts, once for each of seeds 1-8 (the sensors' noise differs). Five clean laps: with fewer,
# reproduction laps right after teaching needed corrections (2026-12-24). Seed 8: with the turn-around on the spot
# (2026-12-25) seeds 1-8 taught with five clean laps learn 5 of 8 (3, 4, 6, 7, 8), seed 8 in 7 laps, seed 1 not
# within 80. The fresh laps need 1 or 2 corrections: the start pose is the circle's centre, and the robot drives
# blind until its first panorama. Writes, in OUT:
#   sil-circuit.leash   the memory, in the runtime's format
#   sil-circuit.txt     what the guest compares with: place_cells=N, reproduction_rounds=R,
#                       reproduction_corrections=C (the laps right after teaching), fresh_lap_corrections=F (seed 1's
#                       lap from the memory in a fresh run), fresh_lap_corrections_worst=W (the worst of the eight)
# Usage: teach_in_sil.sh LEASH_SIL WORLD_FILE OUT. Each run is bounded by timeout (300 s); exit 1 when the circuit
# was not learned (no memory worth deploying).
set -eu
sil=$1
world=$2
out=$3
mkdir -p "$out"
rm -f "$out/sil-circuit.leash" "$out/sil-circuit.txt"
rc=0
timeout 300 "$sil" --scenario circuit --world "$world" --radius-m 0.6 --seed 8 --clean-rounds 5 --reproduce 10 \
  --save-memory "$out/sil-circuit.leash" --out "$out/sil-circuit" > "$out/sil-circuit.log" 2>&1 || rc=$?
cat "$out/sil-circuit.log"
[ "$rc" = 0 ] || { echo "teach_in_sil: leash_sil exit code $rc: the circuit was not learned"; exit 1; }
# One lap from the memory per seed (one teaching round, so exit 1: not taught in one round; the lap is what counts).
seeds="1 2 3 4 5 6 7 8"
for seed in $seeds; do
  rc=0
  timeout 300 "$sil" --scenario circuit --world "$world" --radius-m 0.6 --seed "$seed" --max-rounds 1 --reproduce 0 \
    --load-memory "$out/sil-circuit.leash" --out "$out/sil-fresh-lap-$seed" > "$out/sil-fresh-lap-$seed.log" 2>&1 ||
    rc=$?
  [ "$rc" -le 1 ] || {
    cat "$out/sil-fresh-lap-$seed.log"
    echo "teach_in_sil: the lap from the memory, seed $seed: leash_sil exit code $rc"
    exit 1
  }
done
cat "$out/sil-fresh-lap-1.log"
# shellcheck disable=SC2086  # one argument per seed
/usr/bin/python3 - "$out" $seeds > "$out/sil-circuit.txt" << 'PY'
import json, sys
out = sys.argv[1]
taught = json.load(open(f"{out}/sil-circuit/result.json"))
laps = [json.load(open(f"{out}/sil-fresh-lap-{seed}/result.json"))["rounds"][0]["corrections"] for seed in sys.argv[2:]]
print(f"place_cells={taught['place_cells']}")
print(f"reproduction_rounds={taught['reproduction']['rounds']}")
print(f"reproduction_corrections={taught['reproduction']['corrections']}")
print(f"fresh_lap_corrections={laps[0]}")
print(f"fresh_lap_corrections_worst={max(laps)}")
PY
cat "$out/sil-circuit.txt"
