#!/usr/bin/env python3
"""Runs the learning measurements and writes the results page (docs/results.md) from what the runs wrote.

    host/tools/results.py [--jobs 2] [--suites default,worlds,circuit,varied,excursions,detour,paper,switches]
                          [--seeds 60] [--first-seed 1] [--worlds 20] [--first-world 1] [--seeds-per-world 5]
                          [--excursions 10] [--switch-seeds 10] [--out out/results] [--page docs/results.md]
                          [--readme README.md] [--reuse]

The suites (each run: taught for at most --max-rounds rounds, then --reproduce rounds reproduced):

- default: pick-and-place in the default world (sim/worlds/fig4.yaml), --seeds seeds, with the basins;
- worlds:  pick-and-place in --worlds generated worlds (leash_world_gen, world seeds from --first-world), each with
           --seeds-per-world seeds, with the basins;
- circuit: the circuit in the default world, --seeds seeds;
- varied:  pick-and-place in the default world with the varied teacher (--teacher varied), --seeds seeds;
- excursions: pick-and-place in the default world, the teaching followed by --excursions excursions per gripper
           state (the teacher sets the robot down away from the routes and leads it to the block) and the task
           again until clean, --seeds seeds, with the basins;
- detour:  pick-and-place in the detour world (sim/worlds/detour.yaml: an obstacle on the way from P to B in about
           half the rounds, which only the ultrasonic sensor tells apart), --seeds seeds;
- paper:   pick-and-place in the default world with the paper's model as Sec. II writes it (--model paper), --seeds
           seeds;
- switches: the paper's model with one switch of ours turned on (--model paper+SWITCH), for each switch leash_sil
           lists, --switch-seeds seeds each: which of our departures recovers the most.

A run is learned when leash_sil says so (exit status 0: taught, then every reproduction round without a
correction). The page holds the targets and, per suite, the numbers they are judged on; its header says the
command, the date, the commit and the machine. With --readme the block between the README's
`<!-- results:begin -->` and `<!-- results:end -->` is rewritten with the one-line summary of each suite, so the
README never carries a number the page does not. Every run's result.json stays under OUT/SUITE/, with a stamp of
what made it; --reuse reads a run again when its stamp matches (the same leash_sil, arguments and world file),
so that the model page made after the results page into the same OUT does not run their shared suites twice. Only the standard
library: it runs anywhere python3 does.
"""

import argparse
import datetime
import os
import platform
import shlex
import statistics
import subprocess
import sys
import textwrap
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from sil_seeds import run_seed  # noqa: E402  (the one way a run is started and read)

DEFAULT_WORLD = Path("sim/worlds/fig4.yaml")
DETOUR_WORLD = Path("sim/worlds/detour.yaml")
GRIPPER_STATES = ("open", "small", "big")
README_BEGIN = "<!-- results:begin -->"
README_END = "<!-- results:end -->"
SUITES = ("default", "worlds", "circuit", "varied", "excursions", "detour", "paper", "switches")
PAGE_WIDTH = 116  # the docs' prose width


@dataclass(frozen=True)
class Run:
    suite: str
    scenario: str
    world: Path
    seed: int
    folder: Path
    options: tuple[str, ...]


@dataclass
class Suite:
    name: str
    title: str
    scenario: str
    runs: list[Run] = field(default_factory=list)
    results: list[dict] = field(default_factory=list)
    switch: str | None = None  # the switch of ours a "switches" suite turns on in the paper's model


# ----------------------------------------------------------------------------------------------------------------
# Running
# ----------------------------------------------------------------------------------------------------------------


def generate_worlds(world_gen: Path, first: int, count: int, folder: Path) -> list[Path]:
    folder.mkdir(parents=True, exist_ok=True)
    worlds = []
    for world_seed in range(first, first + count):
        path = folder / f"world-{world_seed}.yaml"
        completed = subprocess.run([str(world_gen), "--seed", str(world_seed), "--out", str(path)],
                                   capture_output=True, text=True, check=False)
        if completed.returncode != 0:
            sys.exit(f"results: leash_world_gen failed on world seed {world_seed}: {completed.stderr.strip()}")
        worlds.append(path)
    return worlds


def model_switches(leash_sil: Path) -> list[str]:
    """The names of the model's switches, as leash_sil lists them (one "name: what the paper has" per line)."""
    completed = subprocess.run([str(leash_sil), "--model-switches"], capture_output=True, text=True, check=False)
    if completed.returncode != 0:
        sys.exit(f"results: {leash_sil} --model-switches failed: {completed.stderr.strip()}")
    return [line.split(":", 1)[0].strip() for line in completed.stdout.splitlines() if line.strip()]


def plan(arguments: argparse.Namespace, worlds: list[Path], switches: list[str]) -> list[Suite]:
    common = ("--max-rounds", str(arguments.max_rounds), "--reproduce", str(arguments.reproduce))
    seeds = range(arguments.first_seed, arguments.first_seed + arguments.seeds)
    switch_seeds = range(arguments.first_seed, arguments.first_seed + arguments.switch_seeds)
    out = arguments.out
    suites = {
        "default": Suite("default", "Pick-and-place, default world", "pick-and-place",
                         [Run("default", "pick-and-place", DEFAULT_WORLD, seed, out / "default", common + ("--basins",))
                          for seed in seeds]),
        "worlds": Suite("worlds", "Pick-and-place, generated worlds", "pick-and-place",
                        [Run("worlds", "pick-and-place", world, seed, out / "worlds" / world.stem,
                             common + ("--basins",))
                         for world in worlds
                         for seed in range(arguments.first_seed, arguments.first_seed + arguments.seeds_per_world)]),
        "circuit": Suite("circuit", "Circuit, default world", "circuit",
                         [Run("circuit", "circuit", DEFAULT_WORLD, seed, out / "circuit", common) for seed in seeds]),
        "varied": Suite("varied", "Pick-and-place, default world, varied teacher", "pick-and-place",
                        [Run("varied", "pick-and-place", DEFAULT_WORLD, seed, out / "varied",
                             common + ("--teacher", "varied")) for seed in seeds]),
        "excursions": Suite("excursions", f"Pick-and-place, default world, {arguments.excursions} excursions per "
                            "gripper state", "pick-and-place",
                            [Run("excursions", "pick-and-place", DEFAULT_WORLD, seed, out / "excursions",
                                 common + ("--basins", "--excursions", str(arguments.excursions))) for seed in seeds]),
        "detour": Suite("detour", "Pick-and-place, detour world (an obstacle on the way to B in about half the "
                        "rounds)", "pick-and-place",
                        [Run("detour", "pick-and-place", DETOUR_WORLD, seed, out / "detour", common) for seed in seeds]),
        "paper": Suite("paper", "Pick-and-place, default world, the paper's model", "pick-and-place",
                       [Run("paper", "pick-and-place", DEFAULT_WORLD, seed, out / "paper", common + ("--model", "paper"))
                        for seed in seeds]),
    }
    planned = []
    for name in arguments.suites:
        if name != "switches":
            planned.append(suites[name])
            continue
        for switch in switches:
            model = f"paper+{switch}"
            planned.append(Suite(f"switch {switch}", model, "pick-and-place",
                                 [Run(f"switch {switch}", "pick-and-place", DEFAULT_WORLD, seed,
                                      out / "switches" / switch, common + ("--model", model))
                                  for seed in switch_seeds], switch=switch))
    return planned


def run_all(leash_sil: Path, suites: list[Suite], jobs: int, reuse: bool) -> None:
    """Every run of every suite through one pool, so the cores stay busy across suites; results keep their order.
    With `reuse`, a run that OUT already holds, made by the same program with the same arguments and world, is read
    again rather than made again (sil_seeds.run_stamp)."""
    runs = [run for suite in suites for run in suite.runs]
    done = [0]

    def one(run: Run) -> dict:
        result = run_seed(leash_sil, run.scenario, run.seed, run.folder, ["--world", str(run.world), *run.options],
                          reuse)
        done[0] += 1
        print(f"results: {done[0]}/{len(runs)} {run.suite} {run.world.stem} seed {run.seed}: "
              f"{'learned' if result['learned'] else 'not learned'}", flush=True)
        return result

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        results = list(pool.map(one, runs))
    position = 0
    for suite in suites:
        suite.results = results[position:position + len(suite.runs)]
        position += len(suite.runs)


# ----------------------------------------------------------------------------------------------------------------
# Summarising
# ----------------------------------------------------------------------------------------------------------------


def median_worst(values: list[float]) -> tuple[float, float] | None:
    return (statistics.median(values), max(values)) if values else None


@dataclass
class Summary:
    runs: int
    taught: int
    learned: int
    reproduction_rounds: int
    reproduction_corrections: int
    teaching_rounds: tuple[float, float] | None
    free_after: dict[str, tuple[float, float] | None]
    free_after_missing: dict[str, int]
    basins: dict[str, tuple[int, int]]          # state -> (reached, starts), pooled over the runs
    runs_basins_at_least_80: dict[str, int]      # state -> runs whose own share is >= 0.8
    runs_with_basins: int
    collisions_teaching: int
    collisions_reproduction: int
    place_cells: tuple[float, float]
    contexts: tuple[float, float]
    runs_without_contexts: int
    excursion_corrections: tuple[float, float] | None   # per run, when the suite has excursions
    contexts_changing_winner: tuple[float, float]
    winner_changing: tuple[int, int, int]      # contexts changing the winner: all, obstacle ahead, near a wall
    correction_starts: tuple[int, int, int] | None   # corrections: all, no context active, no couple winning
    real_time_factor: float


NEAR_WALL_M = 0.5  # a context recruited this close to a wall is the paper's "wall context" kind


def winner_changing(results: list[dict]) -> tuple[int, int, int]:
    contexts = [c for r in results for c in r.get("winner_changing_contexts", [])]
    return (len(contexts), sum(c["obstacle_ahead"] for c in contexts),
            sum(c["wall_distance_m"] < NEAR_WALL_M for c in contexts))


def correction_starts(results: list[dict]) -> tuple[int, int, int] | None:
    starts = [r["correction_starts"] for r in results if "correction_starts" in r]
    if not starts:
        return None
    return (sum(s["total"] for s in starts), sum(s["no_context"] for s in starts), sum(s["no_winner"] for s in starts))


def summarise(suite: Suite) -> Summary:
    results = suite.results
    objects = ("none",) if suite.scenario == "circuit" else ("small", "big")
    free_after = {}
    missing = {}
    for obj in objects:
        values = [r["correction_free_after_rounds"][obj] for r in results]
        free_after[obj] = median_worst([v for v in values if v is not None])
        missing[obj] = sum(v is None for v in values)
    basins: dict[str, tuple[int, int]] = {}
    at_least_80 = {}
    with_basins = [r for r in results if r.get("basin_coverage")]
    for state in GRIPPER_STATES:
        reached = sum(r["basin_coverage"][state]["reached"] for r in with_basins)
        starts = sum(r["basin_coverage"][state]["starts"] for r in with_basins)
        basins[state] = (reached, starts)
        at_least_80[state] = sum((r["basin_coverage"][state]["share"] or 0.0) >= 0.8 for r in with_basins)
    return Summary(
        runs=len(results),
        taught=sum(r["taught"] for r in results),
        learned=sum(r["learned"] for r in results),
        reproduction_rounds=sum(r["reproduction"]["rounds"] for r in results),
        reproduction_corrections=sum(r["reproduction"]["corrections"] for r in results),
        teaching_rounds=median_worst([r["learning_rounds"] for r in results]),
        free_after=free_after,
        free_after_missing=missing,
        basins=basins,
        runs_basins_at_least_80=at_least_80,
        runs_with_basins=len(with_basins),
        collisions_teaching=sum(r["teaching_collisions"] for r in results),
        collisions_reproduction=sum(r["reproduction"]["collisions"] for r in results),
        place_cells=median_worst([r["place_cells"] for r in results]),
        contexts=median_worst([r["contexts"] for r in results]),
        runs_without_contexts=sum(r["contexts"] == 0 for r in results),
        excursion_corrections=median_worst([r["excursions"]["corrections"] for r in results
                                            if r.get("excursions", {}).get("count", 0) > 0]),
        contexts_changing_winner=median_worst([r["contexts_changing_winner"] for r in results]),
        winner_changing=winner_changing(results),
        correction_starts=correction_starts(results),
        real_time_factor=statistics.median(r["real_time_factor"] for r in results),
    )


# ----------------------------------------------------------------------------------------------------------------
# Writing
# ----------------------------------------------------------------------------------------------------------------


def percent(part: int, whole: int) -> str:
    return f"{100.0 * part / whole:.0f} %" if whole else "n/a"


def pair(values: tuple[float, float] | None) -> str:
    return "n/a" if values is None else f"{values[0]:g} / {values[1]:g}"


def mark(ok: bool) -> str:
    return "met" if ok else "**not met**"


def per_100(summary: Summary) -> float:
    if summary.reproduction_rounds == 0:
        return 0.0
    return 100.0 * summary.reproduction_corrections / summary.reproduction_rounds


def target_rows(summary: Summary, scenario: str) -> list[tuple[str, str, str]]:
    """(target, measured, met) for one suite, the targets of the learning as the project states them."""
    rows = [("runs taught and then reproduced with zero corrections >= 95 %",
             f"{summary.learned} of {summary.runs} ({percent(summary.learned, summary.runs)})",
             mark(summary.learned >= 0.95 * summary.runs)),
            ("reproduction corrections <= 1 per 100 rounds",
             f"{per_100(summary):.1f} ({summary.reproduction_corrections} in {summary.reproduction_rounds})",
             mark(per_100(summary) <= 1.0))]
    if scenario == "circuit":
        return rows + [("collisions = 0", f"{summary.collisions_teaching + summary.collisions_reproduction}",
                        mark(summary.collisions_teaching + summary.collisions_reproduction == 0))]
    teaching = summary.teaching_rounds
    rows.append(("teaching rounds median <= 8, worst <= 15",
                 f"{pair(teaching)} ({summary.runs - summary.taught} runs not taught within the rounds allowed)",
                 mark(teaching is not None and teaching[0] <= 8 and teaching[1] <= 15)))
    for obj in ("small", "big"):
        values = summary.free_after[obj]
        ok = values is not None and values[0] <= 5 and values[1] <= 12 and summary.free_after_missing[obj] == 0
        rows.append((f"correction-free after ({obj}) median <= 5, worst <= 12",
                     f"{pair(values)} ({summary.free_after_missing[obj]} runs still corrected in their last)",
                     mark(ok)))
    if summary.runs_with_basins:
        for state in GRIPPER_STATES:
            reached, starts = summary.basins[state]
            rows.append((f"basin starts reaching the right block ({state}) >= 80 %",
                         f"{reached} of {starts} ({percent(reached, starts)})",
                         mark(starts > 0 and reached >= 0.8 * starts)))
    collisions = summary.collisions_teaching + summary.collisions_reproduction
    rows.append(("collisions with walls or blocks = 0",
                 f"{collisions} ({summary.collisions_teaching} teaching, "
                 f"{summary.collisions_reproduction} reproducing)",
                 mark(collisions == 0)))
    return rows


def one_line(suite: Suite, summary: Summary) -> str:
    """The suite in one sentence, for the README."""
    text = (f"{suite.title}: {summary.learned} of {summary.runs} runs learned "
            f"({percent(summary.learned, summary.runs)}), {per_100(summary):.1f} corrections per 100 reproduction "
            f"rounds")
    if summary.teaching_rounds is not None and suite.scenario != "circuit":
        text += f", teaching median {summary.teaching_rounds[0]:g} rounds (worst {summary.teaching_rounds[1]:g})"
    if summary.runs_with_basins:
        reached = sum(r for r, _ in summary.basins.values())
        starts = sum(s for _, s in summary.basins.values())
        text += f", basin starts reaching the right block {percent(reached, starts)}"
    return text + "."


def suite_section(suite: Suite, summary: Summary) -> list[str]:
    runs = suite.runs
    worlds = sorted({run.world for run in runs}, key=lambda path: (len(path.stem), path.stem))
    seeds = sorted({run.seed for run in runs})
    where = (str(worlds[0]) if len(worlds) == 1
             else f"{len(worlds)} generated worlds ({worlds[0].stem} .. {worlds[-1].stem})")
    lines = [f"## {suite.title}", "",
             f"{len(runs)} runs: {where}, seeds {seeds[0]}-{seeds[-1]}, options `{' '.join(runs[0].options)}`.", "",
             "| target | measured | |", "|---|---|---|"]
    lines += [f"| {target} | {measured} | {met} |" for target, measured, met in target_rows(summary, suite.scenario)]
    lines += ["", "| also measured | median / worst |", "|---|---|",
              f"| place cells | {pair(summary.place_cells)} |",
              f"| contexts | {pair(summary.contexts)} ({summary.runs_without_contexts} runs recruit none) |",
              f"| contexts that change the winner in reproduction | {pair(summary.contexts_changing_winner)} |"]
    changing, obstacle, near_wall = summary.winner_changing
    if changing:
        lines.append(f"| those contexts, over all runs: with the obstacle neuron on / recruited within {NEAR_WALL_M:g} m "
                     f"of a wall | {obstacle} / {near_wall} of {changing} |")
    if summary.correction_starts is not None:
        total, no_context, no_winner = summary.correction_starts
        lines.append(f"| corrections over all rounds that began with no context active / with no couple winning | "
                     f"{no_context} / {no_winner} of {total} |")
    if summary.excursion_corrections is not None:
        lines.append(f"| corrections on the excursions of a run (the teaching rounds count those after them too) | "
                     f"{pair(summary.excursion_corrections)} |")
    if suite.scenario == "circuit":
        lines.append(f"| teaching rounds | {pair(summary.teaching_rounds)} |")
        lines.append(f"| correction-free after | {pair(summary.free_after['none'])} "
                     f"({summary.free_after_missing['none']} runs still corrected in their last round) |")
    if summary.runs_with_basins:
        lines.append("| runs whose own basins reach the right block from >= 80 % of starts (open, small, big) | "
                     + ", ".join(str(summary.runs_basins_at_least_80[s]) for s in GRIPPER_STATES)
                     + f" of {summary.runs_with_basins} |")
    lines.append(f"| real-time factor (median, with --jobs runs sharing the CPU) | {summary.real_time_factor:.0f}x |")
    if suite.scenario == "circuit":
        lines += ["", textwrap.fill(circuit_against_paper(summary), PAGE_WIDTH, break_on_hyphens=False)]
    return lines + [""]


def circuit_against_paper(summary: Summary) -> str:
    """The paper's account of its first experiment (Fig. 5) beside what these runs did."""
    changing, obstacle, near_wall = summary.winner_changing
    return (f"The paper's circuit (its Fig. 5): once learned, the contexts \"do not influence the behavior anymore\" "
            f"except one, \"the situation where the robot detects a wall nearby\". Here, over {summary.runs} runs, "
            f"{changing} contexts changed the winning couple in reproduction (per run: median "
            f"{summary.contexts_changing_winner[0]:g}, worst {summary.contexts_changing_winner[1]:g}); "
            f"{obstacle} of them encode an obstacle ahead and {near_wall} were recruited within {NEAR_WALL_M:g} m of "
            f"a wall.")


def subset(suite: Suite, seeds: set[int]) -> Suite:
    """The suite's runs on `seeds` only, for a comparison on the same seeds."""
    pairs = [(run, result) for run, result in zip(suite.runs, suite.results) if run.seed in seeds]
    return Suite(suite.name, suite.title, suite.scenario, [run for run, _ in pairs], [result for _, result in pairs])


def switches_section(suites: list[Suite], summaries: list[Summary]) -> list[str]:
    """One row per model: the paper's with each switch of ours in turn, beside the paper's and ours on the same
    seeds; sorted by runs learned, then by reproduction corrections."""
    switch_suites = [suite for suite in suites if suite.switch is not None]
    if not switch_suites:
        return []
    seeds = {run.seed for run in switch_suites[0].runs}
    rows = [(suite.title, summary) for suite, summary in zip(suites, summaries) if suite.switch is not None]
    rows.sort(key=lambda row: (-row[1].learned, per_100(row[1])))
    references = [(model, summarise(subset(suite, seeds)))
                  for name, model in (("paper", "paper"), ("default", "leash"))
                  for suite in suites if suite.name == name]
    first = switch_suites[0].runs
    lines = ["## The paper's model, one switch of ours at a time", "",
             textwrap.fill(f"Each row: the paper's model (`--model paper`) with one of our departures turned back on "
                           f"(docs/model.md), pick-and-place in {DEFAULT_WORLD}, seeds {min(seeds)}-{max(seeds)}, "
                           f"options `{' '.join(first[0].options[:-2])}`. Sorted by runs learned, then by "
                           f"reproduction corrections; the first row is the switch that recovers the most.",
                           PAGE_WIDTH, break_on_hyphens=False), "",
             "| model | learned | reproduction corrections per 100 rounds | teaching rounds median | "
             "corrections with no context active | contexts median | place cells median |",
             "|---|---|---|---|---|---|---|"]

    def row(model: str, summary: Summary) -> str:
        starts = summary.correction_starts
        no_context = "n/a" if starts is None else f"{starts[1]} of {starts[0]}"
        teaching = "n/a" if summary.teaching_rounds is None else f"{summary.teaching_rounds[0]:g}"
        return (f"| {model} | {summary.learned} of {summary.runs} | {per_100(summary):.1f} | {teaching} | "
                f"{no_context} | {summary.contexts[0]:g} | {summary.place_cells[0]:g} |")

    lines += [row(f"`{model}`", summary) for model, summary in rows]
    lines += [row(f"**`{model}`** (same seeds)", summary) for model, summary in references]
    return lines + [""]


def machine_line(jobs: int) -> str:
    cpu = "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text(encoding="utf-8").splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    return (f"{platform.system()} {platform.machine()}, {os.cpu_count()} cores ({cpu}), {jobs} runs at a time; "
            f"load average {load:.2f} when it started")


def commit_line() -> str:
    def git(*command: str) -> str:
        completed = subprocess.run(["git", *command], capture_output=True, text=True, check=False)
        return completed.stdout.strip() if completed.returncode == 0 else ""
    commit = git("rev-parse", "--short=12", "HEAD") or "unknown"
    dirty = git("status", "--porcelain", "--untracked-files=no")
    return commit + (" with uncommitted changes" if dirty else "")


def write_page(path: Path, suites: list[Suite], summaries: list[Summary], command: str, started: str,
               machine: str, commit: str, minutes: float) -> None:
    intro = ("What the robot learns, measured by the runs themselves. This page is written by "
             "`host/tools/results.py` and by nothing else: do not edit it by hand, run the command again. How the runs "
             "work: [sil.md](sil.md); the model: [model.md](model.md); what was tried before: "
             "[experiment-log.md](experiment-log.md).")
    definitions = ("A run is learned when it is taught (two rounds in a row without a correction for each object "
                   "size and, where an obstacle comes and goes, each object met with it and without it and the last "
                   "round of each clean, within the rounds allowed) and then reproduces every reproduction round "
                   "without a correction. Correction-free after: for each object, the count of its rounds up to its "
                   "last corrected one (the paper: about 15 small and 11 big, one run). Basins (the paper's Fig. 7): after "
                   "teaching, the robot starts with no teacher from a 4 x 4 grid, once per gripper state; a start "
                   "reaches the right block when the first block it arrives at (within 0.6 m) is the one the task "
                   "wants with that gripper state (P open, A small, B big). Collisions: the times the robot's body "
                   "met a wall or a block.")
    lines = ["# Results", "", textwrap.fill(intro, PAGE_WIDTH, break_on_hyphens=False), "",
             f"- command: `{command}`",
             f"- date: {started} (UTC), {minutes:.0f} min",
             f"- commit: {commit} (when the runs started)",
             f"- machine: {machine}", "",
             textwrap.fill(definitions, PAGE_WIDTH, break_on_hyphens=False), "",
             "## Summary", ""]
    lines += [textwrap.fill(f"- {one_line(suite, summary)}", PAGE_WIDTH, subsequent_indent="  ", break_on_hyphens=False)
              for suite, summary in zip(suites, summaries) if suite.switch is None]
    lines.append("")
    for suite, summary in zip(suites, summaries):
        if suite.switch is None:
            lines += suite_section(suite, summary)
    lines += switches_section(suites, summaries)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines), encoding="utf-8")


def update_readme(path: Path, suites: list[Suite], summaries: list[Summary], page: Path) -> None:
    text = path.read_text(encoding="utf-8")
    begin = text.find(README_BEGIN)
    end = text.find(README_END)
    if begin < 0 or end < begin:
        sys.exit(f"results: {path} has no {README_BEGIN} ... {README_END} block to rewrite")
    block = [README_BEGIN, f"Measured by `host/tools/results.py` ([{page.name}]({page.as_posix()})):", ""]
    block += [textwrap.fill(f"- {one_line(suite, summary)}", PAGE_WIDTH, subsequent_indent="  ", break_on_hyphens=False)
              for suite, summary in zip(suites, summaries) if suite.switch is None]
    path.write_text(text[:begin] + "\n".join(block) + "\n" + text[end:], encoding="utf-8")


# ----------------------------------------------------------------------------------------------------------------


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suites", default=",".join(SUITES), help="comma-separated, of " + ", ".join(SUITES))
    parser.add_argument("--seeds", type=int, default=60, help="seeds of the default-world suites")
    parser.add_argument("--first-seed", type=int, default=1)
    parser.add_argument("--worlds", type=int, default=20, help="generated worlds")
    parser.add_argument("--first-world", type=int, default=1, help="the first generated world's seed")
    parser.add_argument("--seeds-per-world", type=int, default=5)
    parser.add_argument("--excursions", type=int, default=10, help="per gripper state, in the excursions suite")
    parser.add_argument("--switch-seeds", type=int, default=10, help="seeds per model of the switches suite")
    parser.add_argument("--max-rounds", type=int, default=40)
    parser.add_argument("--reproduce", type=int, default=20)
    parser.add_argument("--jobs", type=int, default=2, help="runs at the same time")
    parser.add_argument("--leash-sil", type=Path, default=Path("build/release/sim/apps/leash_sil"))
    parser.add_argument("--leash-world-gen", type=Path, default=Path("build/release/sim/apps/leash_world_gen"))
    parser.add_argument("--out", type=Path, default=Path("out/results"))
    parser.add_argument("--page", type=Path, default=Path("docs/results.md"))
    parser.add_argument("--readme", type=Path, default=None, help="rewrite this README's results block")
    parser.add_argument("--reuse", action="store_true",
                        help="read the runs OUT already holds from the same leash_sil, arguments and world files "
                             "instead of making them again (the two pages share the default world and the circuit)")
    arguments = parser.parse_args()
    arguments.suites = [name.strip() for name in arguments.suites.split(",") if name.strip()]
    unknown = sorted(set(arguments.suites) - set(SUITES))
    if unknown or not arguments.suites:
        print(f"results: unknown suite {', '.join(unknown) or '(none given)'}", file=sys.stderr)
        return 2
    for name in ("seeds", "worlds", "seeds_per_world", "switch_seeds", "max_rounds", "jobs"):
        if getattr(arguments, name) < 1:
            print(f"results: --{name.replace('_', '-')} must be at least 1", file=sys.stderr)
            return 2
    needed = [arguments.leash_sil] + ([arguments.leash_world_gen] if "worlds" in arguments.suites else [])
    for program in needed:
        if not program.exists():
            print(f"results: {program} not found: build first", file=sys.stderr)
            return 2

    started = datetime.datetime.now(datetime.timezone.utc)
    machine = machine_line(arguments.jobs)
    commit = commit_line()
    worlds = (generate_worlds(arguments.leash_world_gen, arguments.first_world, arguments.worlds,
                              arguments.out / "world-files") if "worlds" in arguments.suites else [])
    switches = model_switches(arguments.leash_sil) if "switches" in arguments.suites else []
    suites = plan(arguments, worlds, switches)
    run_all(arguments.leash_sil, suites, arguments.jobs, arguments.reuse)
    summaries = [summarise(suite) for suite in suites]
    minutes = (datetime.datetime.now(datetime.timezone.utc) - started).total_seconds() / 60.0
    command = " ".join(["host/tools/results.py", *map(shlex.quote, sys.argv[1:])])
    write_page(arguments.page, suites, summaries, command, started.strftime("%Y-%m-%d %H:%M"), machine, commit,
               minutes)
    if arguments.readme is not None:
        update_readme(arguments.readme, suites, summaries, arguments.page)
    for suite, summary in zip(suites, summaries):
        if suite.switch is None:
            print(one_line(suite, summary))
    print(f"results: wrote {arguments.page}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
