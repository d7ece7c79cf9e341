#!/usr/bin/env python3
"""Runs leash_sil over several seeds and summarises them (median and worst), the way the SIL targets are stated.

    host/tools/sil_seeds.py --scenario circuit --seeds 10 [--first-seed 1] [--jobs 1]
                            [--leash-sil build/release/sim/apps/leash_sil] [--out out/seeds]
                            [-- extra leash_sil options]

A seed has learned the task when leash_sil says so (exit status 0: taught, then reproduced without a correction).
Each seed's result.json stays in OUT/seed-N/. The summary ends with where the reproduction's corrections started:
the leg (to_pick, to_drop, to_return; lap for the circuit), the block they were within `--near-m` of, and how many
began where no context was active, taken from each seed's run-data.json. `--first-seed` measures a fresh set of
seeds: a change chosen on seeds 1-20 looks better there than it is (docs/experiment-log.md, tenth round). With `--jobs` above
1 the runs share the CPU, and the real-time factors are lower than one run alone. Only the standard library: it
runs anywhere python3 does.
"""

import argparse
import functools
import hashlib
import json
import math
import statistics
import subprocess
import sys
from collections import Counter
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path


STAMP_FILE = "run-stamp.json"


@functools.lru_cache(maxsize=None)
def file_digest(path: Path) -> str:
    """The file's SHA-256, or "unreadable" (leash_sil will say why when it runs)."""
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        return "unreadable"


def run_stamp(leash_sil: Path, arguments: list[str]) -> dict:
    """What makes two runs the same run: the program's bytes, its arguments, and the bytes of the world it reads
    (the SIL is deterministic given these)."""
    stamp = {"leash_sil_sha256": file_digest(leash_sil.resolve()), "arguments": arguments}
    if "--world" in arguments[:-1]:
        stamp["world_sha256"] = file_digest(Path(arguments[arguments.index("--world") + 1]).resolve())
    return stamp


def run_seed(leash_sil: Path, scenario: str, seed: int, out: Path, extra: list[str], reuse: bool = False) -> dict:
    """The seed's result.json, with `learned` added from leash_sil's exit status. With `reuse`, a run already in the
    seed's folder with the same stamp (run_stamp) is read instead of made again."""
    folder = out / f"seed-{seed}"
    arguments = ["--scenario", scenario, "--seed", str(seed), "--out", str(folder), *extra]
    stamp = run_stamp(leash_sil, arguments)
    returncode = None
    if reuse:
        try:
            kept = json.loads((folder / STAMP_FILE).read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError):
            kept = None
        if isinstance(kept, dict) and kept.get("run") == stamp and isinstance(kept.get("returncode"), int):
            returncode = kept["returncode"]
    if returncode is None:
        (folder / STAMP_FILE).unlink(missing_ok=True)
        completed = subprocess.run([str(leash_sil), *arguments], capture_output=True, text=True, check=False)
        if completed.returncode == 2:
            sys.exit(f"sil_seeds: leash_sil refused seed {seed}: {completed.stderr.strip()}")
        returncode = completed.returncode
    try:
        with open(folder / "result.json", encoding="utf-8") as file:
            result = json.load(file)
    except (OSError, json.JSONDecodeError) as error:
        sys.exit(f"sil_seeds: seed {seed} left no readable result (leash_sil exit status {returncode}): {error}")
    (folder / STAMP_FILE).write_text(json.dumps({"run": stamp, "returncode": returncode}), encoding="utf-8")
    result["learned"] = returncode == 0
    return result


def reproduction_corrections(folder: Path, result: dict, near_m: float) -> list[tuple[str, str, bool]] | None:
    """(leg, place, context active) for each correction of the reproduction rounds (those after the teaching), from
    the seed's run-data.json; the place is "at" the block the correction started within `near_m` of, else "on the
    way". None when the seed left no run-data.json, or one that cannot be read (not JSON, a field missing)."""
    try:
        with open(folder / "run-data.json", encoding="utf-8") as file:
            run_data = json.load(file)
        blocks = run_data.get("world", {}).get("blocks", [])
        found = []
        for correction in run_data.get("corrections", []):
            if correction["round"] <= result["learning_rounds"]:
                continue
            near = [block["name"] for block in blocks
                    if math.hypot(correction["x_m"] - block["x_m"], correction["y_m"] - block["y_m"]) < near_m]
            place = f"at {near[0]}" if near else "on the way"
            found.append((correction["phase"], place, correction["active_context"] >= 0))
        return found
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None


def print_where(folders: list[Path], results: list[dict], near_m: float) -> None:
    """The counts of the seeds' reproduction corrections per leg and place, most first; names the seeds left out."""
    counts: Counter = Counter()
    without_context: Counter = Counter()
    missing = []
    for folder, result in zip(folders, results):
        corrections = reproduction_corrections(folder, result, near_m)
        if corrections is None:
            missing.append(folder.name)
            continue
        for leg, place, context_active in corrections:
            counts[(leg, place)] += 1
            without_context[(leg, place)] += 0 if context_active else 1
    print(f"where the reproduction corrections started (within {near_m:g} m of a block): {sum(counts.values())}, "
          f"{sum(without_context.values())} with no context active")
    for (leg, place), count in sorted(counts.items(), key=lambda item: (-item[1], item[0])):
        print(f"  {leg} {place}: {count} ({without_context[(leg, place)]} with no context active)")
    if missing:
        print(f"  left out, no readable run-data.json: {', '.join(missing)}")


def describe(values: list[float], unit: str = "") -> str:
    return f"median {statistics.median(values):g}{unit}, worst {max(values):g}{unit}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="circuit", choices=["circuit", "pick-and-place"])
    parser.add_argument("--seeds", type=int, default=10, help="how many seeds")
    parser.add_argument("--first-seed", type=int, default=1, help="the first seed (seeds FIRST..FIRST+N-1)")
    parser.add_argument("--jobs", type=int, default=1, help="runs at the same time")
    parser.add_argument("--leash-sil", type=Path, default=Path("build/release/sim/apps/leash_sil"))
    parser.add_argument("--out", type=Path, default=Path("out/seeds"))
    parser.add_argument("--near-m", type=float, default=1.2,
                        help="a correction this close to a block's centre is counted at that block (metres)")
    parser.add_argument("extra", nargs="*", help="options passed on to leash_sil (after --)")
    arguments = parser.parse_args()
    if not arguments.leash_sil.exists():
        print(f"sil_seeds: {arguments.leash_sil} not found: build first", file=sys.stderr)
        return 2
    if arguments.seeds < 1 or arguments.jobs < 1:
        print("sil_seeds: --seeds and --jobs must be at least 1", file=sys.stderr)
        return 2

    seeds = list(range(arguments.first_seed, arguments.first_seed + arguments.seeds))
    with ThreadPoolExecutor(max_workers=arguments.jobs) as pool:
        results = list(pool.map(lambda seed: run_seed(arguments.leash_sil, arguments.scenario, seed, arguments.out,
                                                      arguments.extra), seeds))
    print(f"{arguments.scenario}, seeds {seeds[0]}-{seeds[-1]}")
    print(f"{'seed':>4} {'learned':>7} {'teaching':>8} {'repro corr':>10} {'free after':>20} {'cells':>5} "
          f"{'contexts':>8} {'x real time':>11}")
    for seed, result in zip(seeds, results):
        print(f"{seed:>4} {'yes' if result['learned'] else 'no':>7} {result['learning_rounds']:>8} "
              f"{result['reproduction']['corrections']:>10} {json.dumps(result['correction_free_after_rounds']):>20} "
              f"{result['place_cells']:>5} {result['contexts']:>8} {result['real_time_factor']:>11.0f}")
    print(f"learned: {sum(r['learned'] for r in results)} of {len(results)} seeds")
    print("teaching rounds:", describe([r["learning_rounds"] for r in results]))
    print("reproduction corrections:", describe([r["reproduction"]["corrections"] for r in results]))
    print("real time factor: median", f"{statistics.median(r['real_time_factor'] for r in results):.0f}x,",
          f"slowest {min(r['real_time_factor'] for r in results):.0f}x")
    print_where([arguments.out / f"seed-{seed}" for seed in seeds], results, arguments.near_m)
    return 0


if __name__ == "__main__":
    sys.exit(main())
