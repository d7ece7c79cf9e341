"""host/tools/sil_seeds.py against a stand-in leash_sil that writes known results."""

import os
import subprocess
import sys
import tempfile
import textwrap
import unittest
from pathlib import Path

TOOL = Path(os.environ.get("LEASH_SIL_SEEDS", Path(__file__).resolve().parents[3] / "host/tools/sil_seeds.py"))

# Seed n teaches in 10 + n rounds, needs n corrections in reproduction and runs at 100 + n times real time; like
# leash_sil, it exits 0 when the task was learned, here for the even seeds, and 1 otherwise. Its run-data.json has
# one correction in the teaching, the n of the reproduction 0.5 m in front of P leaving it (every other one with no
# context active, starting with the first), and one more far from any block. From seed 40 on there is none, but for
# seed 43, whose corrections have no position.
FAKE_LEASH_SIL = textwrap.dedent("""\
    #!/usr/bin/env python3
    import json, sys
    from pathlib import Path
    arguments = dict(zip(sys.argv[1::2], sys.argv[2::2]))
    seed = int(arguments["--seed"])
    out = Path(arguments["--out"])
    out.mkdir(parents=True, exist_ok=True)
    (out / "result.json").write_text(json.dumps({
        "learning_rounds": 10 + seed, "reproduction": {"rounds": 10, "corrections": seed},
        "correction_free_after_rounds": {"none": seed}, "place_cells": 40, "contexts": 2,
        "real_time_factor": 100.0 + seed}))
    first = 11 + seed
    corrections = [{"round": 1, "phase": "to_drop", "x_m": 3.0, "y_m": 4.5, "active_context": -1}]
    corrections += [{"round": first, "phase": "to_drop", "x_m": 3.0, "y_m": 4.5,
                     "active_context": -1 if k % 2 == 0 else 3} for k in range(seed)]
    corrections.append({"round": first + 1, "phase": "to_return", "x_m": 5.0, "y_m": 5.0, "active_context": 0})
    blocks = [{"name": "P", "x_m": 3.0, "y_m": 5.0}, {"name": "A", "x_m": 1.0, "y_m": 2.5}]
    if seed == 43:
        corrections = [{"round": first, "phase": "to_drop"}]
    if seed < 40 or seed == 43:
        (out / "run-data.json").write_text(json.dumps({"world": {"blocks": blocks}, "corrections": corrections}))
    sys.exit(0 if seed % 2 == 0 else 1)
""")


class SilSeedsTest(unittest.TestCase):
    def setUp(self):
        self.folder = Path(tempfile.mkdtemp())
        self.fake = self.folder / "leash_sil"
        self.fake.write_text(FAKE_LEASH_SIL)
        self.fake.chmod(0o755)

    def run_tool(self, seeds, *options):
        return subprocess.run([sys.executable, str(TOOL), "--seeds", str(seeds), "--leash-sil", str(self.fake),
                               "--out", str(self.folder / "out"), *options], capture_output=True, text=True, check=False)

    def test_median_and_worst_over_the_seeds(self):
        completed = self.run_tool(4)
        self.assertEqual(completed.returncode, 0, completed.stderr)
        self.assertIn("teaching rounds: median 12.5, worst 14", completed.stdout)
        self.assertIn("reproduction corrections: median 2.5, worst 4", completed.stdout)
        self.assertIn("real time factor: median 102x, slowest 101x", completed.stdout)
        self.assertIn("learned: 2 of 4 seeds", completed.stdout)
        self.assertTrue((self.folder / "out/seed-4/result.json").exists())

    def test_where_the_reproduction_corrections_started(self):
        completed = self.run_tool(3)
        self.assertEqual(completed.returncode, 0, completed.stderr)
        self.assertIn("where the reproduction corrections started (within 1.2 m of a block): 9, 4 with no context "
                      "active", completed.stdout)
        self.assertIn("  to_drop at P: 6 (4 with no context active)\n  to_return on the way: 3 (0 with no context "
                      "active)\n", completed.stdout)
        narrow = self.run_tool(1, "--near-m", "0.4")
        self.assertIn("  to_drop on the way: 1 (1 with no context active)", narrow.stdout)

    def test_a_fresh_set_of_seeds_run_at_the_same_time(self):
        completed = self.run_tool(3, "--first-seed", "41", "--jobs", "2")
        self.assertEqual(completed.returncode, 0, completed.stderr)
        self.assertIn("seeds 41-43", completed.stdout)
        self.assertIn("teaching rounds: median 52, worst 53", completed.stdout)
        self.assertIn("learned: 1 of 3 seeds", completed.stdout)
        rows = [line.split() for line in completed.stdout.splitlines() if line.split()[:1] in (["41"], ["42"], ["43"])]
        self.assertEqual([row[:2] for row in rows], [["41", "no"], ["42", "yes"], ["43", "no"]])
        self.assertFalse((self.folder / "out/seed-1").exists())
        self.assertIn("left out, no readable run-data.json: seed-41, seed-42, seed-43", completed.stdout)

    def test_a_run_that_leaves_no_result_is_a_clear_error(self):
        self.fake.write_text("#!/usr/bin/env python3\nimport sys\nsys.exit(-6 % 256)\n")
        completed = self.run_tool(2)
        self.assertEqual(completed.returncode, 1)
        self.assertIn("seed 1 left no readable result (leash_sil exit status 250)", completed.stderr)

    def test_no_seeds_is_a_clear_error(self):
        completed = self.run_tool(0)
        self.assertEqual(completed.returncode, 2)
        self.assertIn("at least 1", completed.stderr)

    def test_a_missing_program_is_a_clear_error(self):
        completed = subprocess.run([sys.executable, str(TOOL), "--leash-sil", str(self.folder / "nothing")],
                                   capture_output=True, text=True, check=False)
        self.assertEqual(completed.returncode, 2)
        self.assertIn("not found", completed.stderr)


if __name__ == "__main__":
    unittest.main()
