#!/usr/bin/env python3
"""Runs leash_sil over several seeds and summarises them (median and worst), the way the SIL targets are stated.

    host/tools/sil_seeds.py --scenario circuit --seeds 10 [--leash-sil build/release/sim/apps/leash_sil]
                            [--out out/seeds] [-- extra leash_sil options]

Each seed's result.json stays in OUT/seed-N/. Only the standard library: it runs anywhere python3 does.
"""

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path


def run_seed(leash_sil: Path, scenario: str, seed: int, out: Path, extra: list[str]) -> dict:
    folder = out / f"seed-{seed}"
    command = [str(leash_sil), "--scenario", scenario, "--seed", str(seed), "--out", str(folder), *extra]
    completed = subprocess.run(command, capture_output=True, text=True, check=False)
    if completed.returncode == 2:
        sys.exit(f"sil_seeds: leash_sil refused seed {seed}: {completed.stderr.strip()}")
    with open(folder / "result.json", encoding="utf-8") as file:
        return json.load(file)


def describe(values: list[float], unit: str = "") -> str:
    return f"median {statistics.median(values):g}{unit}, worst {max(values):g}{unit}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="circuit", choices=["circuit", "pick-and-place"])
    parser.add_argument("--seeds", type=int, default=10, help="seeds 1..N")
    parser.add_argument("--leash-sil", type=Path, default=Path("build/release/sim/apps/leash_sil"))
    parser.add_argument("--out", type=Path, default=Path("out/seeds"))
    parser.add_argument("extra", nargs="*", help="options passed on to leash_sil (after --)")
    arguments = parser.parse_args()
    if not arguments.leash_sil.exists():
        print(f"sil_seeds: {arguments.leash_sil} not found: build first", file=sys.stderr)
        return 2

    results = [run_seed(arguments.leash_sil, arguments.scenario, seed, arguments.out, arguments.extra)
               for seed in range(1, arguments.seeds + 1)]
    print(f"{arguments.scenario}, seeds 1-{arguments.seeds}")
    print(f"{'seed':>4} {'teaching':>8} {'repro corr':>10} {'free after':>20} {'cells':>5} {'contexts':>8} {'x real time':>11}")
    for seed, result in enumerate(results, start=1):
        print(f"{seed:>4} {result['learning_rounds']:>8} {result['reproduction']['corrections']:>10} "
              f"{json.dumps(result['correction_free_after_rounds']):>20} {result['place_cells']:>5} "
              f"{result['contexts']:>8} {result['real_time_factor']:>11.0f}")
    print("teaching rounds:", describe([r["learning_rounds"] for r in results]))
    print("reproduction corrections:", describe([r["reproduction"]["corrections"] for r in results]))
    print("real time factor: median", f"{statistics.median(r['real_time_factor'] for r in results):.0f}x,",
          f"slowest {min(r['real_time_factor'] for r in results):.0f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
