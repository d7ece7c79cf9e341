"""host/tools/results.py against stand-ins for leash_sil and leash_world_gen that write known results."""

import os
import subprocess
import sys
import tempfile
import textwrap
import unittest
from pathlib import Path

TOOL = Path(os.environ.get("LEASH_RESULTS", Path(__file__).resolve().parents[3] / "host/tools/results.py"))

# Seed n: learned (exit 0, no reproduction correction) for even n, else n corrections in its 20 reproduction
# rounds; taught in 6 + n rounds, but seed 3 is not taught within its 40; correction-free after n small rounds and
# n + 1 big ones, except seed 1 whose last big round was corrected; with --basins, 12 of 15 open starts reach P,
# 15 - n small ones reach A and all 15 big ones B; one collision in seed 2's teaching; with --excursions N, 3 N
# excursions with 2 n corrections among them. The varied teacher's runs (--teacher varied) are all learned. The
# model has two switches, alpha and beta; with --model paper no run is learned, paper+beta learns every run, and
# paper+alpha the even seeds. In the circuit, each run has one context changing the winner, with the obstacle
# neuron on and 0.3 m from a wall for odd seeds. Every run's corrections: 10, 4 of them with no context active and
# 1 with no couple winning. Each call appends its arguments to calls.txt.
FAKE_LEASH_SIL = textwrap.dedent("""\
    #!/usr/bin/env python3
    import json, sys
    from pathlib import Path
    argv = sys.argv[1:]
    if argv == ["--model-switches"]:
        print("alpha: the paper's alpha")
        print("beta: the paper's beta")
        sys.exit(0)
    value = lambda name: argv[argv.index(name) + 1]
    seed = int(value("--seed"))
    out = Path(value("--out"))
    out.mkdir(parents=True, exist_ok=True)
    with open(Path(__file__).parent / "calls.txt", "a") as calls:
        calls.write(" ".join(argv) + "\\n")
    varied = "--teacher" in argv and value("--teacher") == "varied"
    model = value("--model") if "--model" in argv else "leash"
    learned = {"paper": False, "paper+beta": True}.get(model, seed % 2 == 0 or varied)
    circuit = value("--scenario") == "circuit"
    changing = [{"obstacle_ahead": seed % 2 == 1, "wall_distance_m": 0.3 if seed % 2 == 1 else 1.5}] if circuit else []
    result = {
        "taught": seed != 3, "learning_rounds": 40 if seed == 3 else 6 + seed,
        "reproduction": {"rounds": 20, "corrections": 0 if learned else seed, "collisions": 0},
        "teaching_collisions": 1 if seed == 2 else 0,
        "correction_free_after_rounds": {"small": seed, "big": None if seed == 1 else seed + 1, "none": seed},
        "place_cells": 10 + seed, "contexts": seed - 1, "contexts_changing_winner": len(changing),
        "winner_changing_contexts": changing, "correction_starts": {"total": 10, "no_context": 4, "no_winner": 1},
        "real_time_factor": 150.0, "basin_coverage": None}
    if "--basins" in argv:
        def counts(reached, target):
            return {"reached": reached, "starts": 15, "share": reached / 15, "target_block": target}
        result["basin_coverage"] = {"open": counts(12, "P"), "small": counts(15 - seed, "A"), "big": counts(15, "B"),
                                    "overall": {"reached": 42 - seed, "starts": 45, "share": (42 - seed) / 45}}
    if "--excursions" in argv:
        count = 3 * int(value("--excursions"))
        result["excursions"] = {"count": count, "arrived": count, "corrections": 2 * seed}
    (out / "result.json").write_text(json.dumps(result))
    sys.exit(0 if learned else 1)
""")

FAKE_WORLD_GEN = textwrap.dedent("""\
    #!/usr/bin/env python3
    import sys
    argv = sys.argv[1:]
    seed = int(argv[argv.index("--seed") + 1])
    if seed == 99:
        sys.exit("leash_world_gen: no layout found")
    open(argv[argv.index("--out") + 1], "w").write(f"# world {seed}\\n")
""")


class ResultsTest(unittest.TestCase):
    def setUp(self):
        self.folder = Path(tempfile.mkdtemp())
        for name, text in (("leash_sil", FAKE_LEASH_SIL), ("leash_world_gen", FAKE_WORLD_GEN)):
            (self.folder / name).write_text(text)
            (self.folder / name).chmod(0o755)
        self.page = self.folder / "results.md"
        self.readme = self.folder / "README.md"
        self.readme.write_text("# leash\n\nintro\n\n<!-- results:begin -->\nold numbers\n<!-- results:end -->\n\nrest\n")

    def run_tool(self, *options):
        return subprocess.run([sys.executable, str(TOOL), "--leash-sil", str(self.folder / "leash_sil"),
                               "--leash-world-gen", str(self.folder / "leash_world_gen"),
                               "--out", str(self.folder / "out"), "--page", str(self.page), *options],
                              capture_output=True, text=True, check=False)

    def test_default_world_suite_page(self):
        completed = self.run_tool("--suites", "default", "--seeds", "4", "--jobs", "2", "--readme", str(self.readme))
        self.assertEqual(completed.returncode, 0, completed.stderr)
        page = self.page.read_text()
        self.assertIn("command: `host/tools/results.py --leash-sil ", page)
        self.assertIn("--suites default --seeds 4 --jobs 2", page)
        self.assertIn("| runs taught and then reproduced with zero corrections >= 95 % | 2 of 4 (50 %) | **not met** |",
                      page)
        self.assertIn("| reproduction corrections <= 1 per 100 rounds | 5.0 (4 in 80) | **not met** |", page)
        self.assertIn("| teaching rounds median <= 8, worst <= 15 | 9 / 40 (1 runs not taught within the rounds "
                      "allowed) | **not met** |", page)
        self.assertIn("| correction-free after (small) median <= 5, worst <= 12 | 2.5 / 4 (0 runs still corrected in "
                      "their last) | met |", page)
        self.assertIn("| correction-free after (big) median <= 5, worst <= 12 | 4 / 5 (1 runs still corrected in "
                      "their last) | **not met** |", page)
        self.assertIn("| basin starts reaching the right block (open) >= 80 % | 48 of 60 (80 %) | met |", page)
        self.assertIn("| basin starts reaching the right block (small) >= 80 % | 50 of 60 (83 %) | met |", page)
        self.assertIn("| collisions with walls or blocks = 0 | 1 (1 teaching, 0 reproducing) | **not met** |", page)
        self.assertIn("| contexts | 1.5 / 3 (1 runs recruit none) |", page)
        readme = self.readme.read_text()
        self.assertTrue(readme.startswith("# leash\n\nintro\n\n<!-- results:begin -->\n"))
        self.assertTrue(readme.endswith("<!-- results:end -->\n\nrest\n"))
        self.assertNotIn("old numbers", readme)
        self.assertIn("- Pick-and-place, default world: 2 of 4 runs learned (50 %), 5.0 corrections per 100 "
                      "reproduction rounds, teaching median 9 rounds (worst 40), basin starts reaching the right "
                      "block 88 %.", " ".join(readme.split()))

    def test_every_suite_runs_with_its_own_options(self):
        completed = self.run_tool("--seeds", "2", "--worlds", "3", "--first-world", "7", "--seeds-per-world", "2",
                                  "--excursions", "4", "--switch-seeds", "2")
        self.assertEqual(completed.returncode, 0, completed.stderr)
        calls = [call for call in (self.folder / "calls.txt").read_text().splitlines() if call != "--model-switches"]
        # 2 default + 3 worlds x 2 + 2 circuit + 2 varied + 2 excursions + 2 detour + 2 paper + 2 switches x 2.
        self.assertEqual(len(calls), 22)
        self.assertEqual(sum("sim/worlds/detour.yaml" in call for call in calls), 2)
        self.assertEqual(sum("--model paper" in call for call in calls), 6)
        self.assertEqual(sum("--excursions 4" in call for call in calls), 2)
        self.assertEqual(sum("--teacher varied" in call for call in calls), 2)
        self.assertEqual(sum("--scenario circuit" in call for call in calls), 2)
        self.assertEqual(sum("world-9.yaml" in call for call in calls), 2)
        self.assertTrue(all("--reproduce 20" in call and "--max-rounds 40" in call for call in calls))
        self.assertFalse(any("--basins" in call for call in calls if "--scenario circuit" in call))
        page = self.page.read_text()
        self.assertIn("6 runs: 3 generated worlds (world-7 .. world-9), seeds 1-2", page)
        self.assertIn("## Pick-and-place, default world, varied teacher", page)
        self.assertIn("## Pick-and-place, default world, 4 excursions per gripper state", page)
        self.assertIn("| corrections on the excursions of a run (the teaching rounds count those after them too) | "
                      "3 / 4 |", page)
        self.assertIn("| runs taught and then reproduced with zero corrections >= 95 % | 2 of 2 (100 %) | met |", page)

    def test_reuse_reads_again_only_the_runs_made_by_the_same_program_and_arguments(self):
        calls = self.folder / "calls.txt"
        self.assertEqual(self.run_tool("--suites", "default,circuit", "--seeds", "2").returncode, 0)
        self.assertEqual(len(calls.read_text().splitlines()), 4)
        first_page = self.page.read_text()
        # The model page's suites after the results page's: default and circuit are read again, paper is run.
        completed = self.run_tool("--suites", "default,circuit,paper", "--seeds", "2", "--reuse")
        self.assertEqual(completed.returncode, 0, completed.stderr)
        made = calls.read_text().splitlines()[4:]
        self.assertEqual(len(made), 2)
        self.assertTrue(all("--model paper" in call for call in made))
        self.assertIn(first_page.split("## Pick-and-place, default world")[1].split("##")[0], self.page.read_text())
        # Other arguments (here --reproduce) or another program: made again.
        self.assertEqual(self.run_tool("--suites", "default", "--seeds", "2", "--reuse", "--reproduce",
                                       "10").returncode, 0)
        self.assertEqual(len(calls.read_text().splitlines()), 8)
        with open(self.folder / "leash_sil", "a") as program:
            program.write("# another build\n")
        self.assertEqual(self.run_tool("--suites", "default", "--seeds", "2", "--reuse", "--reproduce",
                                       "10").returncode, 0)
        self.assertEqual(len(calls.read_text().splitlines()), 10)
        # A stamp that is not one (truncated, or another JSON value) makes the run again, with no crash.
        for text in ('{"run": ', '[1, 2]'):
            for stamp in (self.folder / "out" / "default").glob("seed-*/run-stamp.json"):
                stamp.write_text(text)
            completed = self.run_tool("--suites", "default", "--seeds", "2", "--reuse", "--reproduce", "10")
            self.assertEqual(completed.returncode, 0, completed.stderr)
        self.assertEqual(len(calls.read_text().splitlines()), 14)
        # Without --reuse every run is made again.
        self.assertEqual(self.run_tool("--suites", "default", "--seeds", "2", "--reproduce", "10").returncode, 0)
        self.assertEqual(len(calls.read_text().splitlines()), 16)

    def test_the_paper_and_its_switches_are_compared_on_the_same_seeds(self):
        completed = self.run_tool("--suites", "default,paper,switches", "--seeds", "4", "--switch-seeds", "2",
                                  "--readme", str(self.readme))
        self.assertEqual(completed.returncode, 0, completed.stderr)
        page = self.page.read_text()
        self.assertIn("## Pick-and-place, default world, the paper's model", page)
        self.assertIn("seeds 1-2, options `--max-rounds 40 --reproduce 20`", " ".join(page.split()))
        rows = [line for line in page.splitlines() if line.startswith("| `paper+") or line.startswith("| **`")]
        self.assertEqual(rows, [
            "| `paper+beta` | 2 of 2 | 0.0 | 7.5 | 8 of 20 | 0.5 | 11.5 |",
            "| `paper+alpha` | 1 of 2 | 2.5 | 7.5 | 8 of 20 | 0.5 | 11.5 |",
            "| **`paper`** (same seeds) | 0 of 2 | 7.5 | 7.5 | 8 of 20 | 0.5 | 11.5 |",
            "| **`leash`** (same seeds) | 1 of 2 | 2.5 | 7.5 | 8 of 20 | 0.5 | 11.5 |"])
        self.assertIn("| corrections over all rounds that began with no context active / with no couple winning | "
                      "16 / 4 of 40 |", page)
        readme = self.readme.read_text()
        self.assertIn("the paper's model: 0 of 4 runs learned", readme)
        self.assertNotIn("paper+beta", readme)

    def test_the_circuit_is_set_beside_the_papers_fig_5(self):
        completed = self.run_tool("--suites", "circuit", "--seeds", "3")
        self.assertEqual(completed.returncode, 0, completed.stderr)
        page = " ".join(self.page.read_text().split())
        self.assertIn("| those contexts, over all runs: with the obstacle neuron on / recruited within 0.5 m of a wall | "
                      "2 / 2 of 3 |", page)
        self.assertIn("Here, over 3 runs, 3 contexts changed the winning couple in reproduction (per run: median 1, "
                      "worst 1); 2 of them encode an obstacle ahead and 2 were recruited within 0.5 m of a wall.", page)

    def test_bad_arguments_are_refused_before_any_run(self):
        for options, message in ((("--suites", "default,nope"), "unknown suite nope"),
                                 (("--seeds", "0"), "--seeds must be at least 1"),
                                 (("--leash-sil", str(self.folder / "missing")), "not found: build first")):
            completed = self.run_tool(*options)
            self.assertEqual(completed.returncode, 2, completed.stdout)
            self.assertIn(message, completed.stderr)
        self.assertFalse((self.folder / "calls.txt").exists())

    def test_a_world_the_generator_refuses_stops_the_measurement(self):
        completed = self.run_tool("--suites", "worlds", "--worlds", "1", "--first-world", "99")
        self.assertNotEqual(completed.returncode, 0)
        self.assertIn("leash_world_gen failed on world seed 99", completed.stderr)

    def test_readme_without_the_block_is_a_clear_error(self):
        self.readme.write_text("# leash\n")
        completed = self.run_tool("--suites", "circuit", "--seeds", "1", "--readme", str(self.readme))
        self.assertNotEqual(completed.returncode, 0)
        self.assertIn("has no <!-- results:begin -->", completed.stderr)


if __name__ == "__main__":
    unittest.main()
