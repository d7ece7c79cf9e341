"""Record then plot: leash_sil publishes a short circuit run over Cyclone DDS on loopback, leash_telemetry records
it in another process, and leash_plot draws the figures from the recording. The place cells, contexts and
corrections rebuilt from the recording must be the ones the run itself wrote to run-data.json.

    ctest -R test_record_then_plot   (ctest sets the paths below; domain id 120)
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SIL = os.environ["LEASH_SIL"]
TELEMETRY_TOOL = os.environ["LEASH_TELEMETRY_TOOL"]
PLOT = Path(os.environ["LEASH_PLOT"])
WORLD = os.environ["LEASH_WORLD"]
DDS_CONFIG = os.environ["LEASH_DDS_LOOPBACK_CONFIG"]
DOMAIN_ID = "120"

sys.path.insert(0, str(PLOT.parent))
from recording import run_data_from_recording  # noqa: E402
from telemetry_recorder import start_recorder, stop_recorder  # noqa: E402  (the tool's folder is only known at run time)

# leash_sil waits for the publisher rather than drop a sample, so every step is recorded and an event's pose is its
# own step's, to float precision. A correction is the exception: the run records it on the step the teacher
# deflects the joystick, the event comes on the next step, when the controller sees the interaction; the robot
# moves at most 0.3 m/s x 0.05 s between them.
POSITION_TOLERANCE_M = 0.001
CORRECTION_TOLERANCE_M = 0.015
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
# leash_sil: 0 learned, 1 ran but not learned (three rounds do not teach the circuit), 2 bad arguments. Seed 4
# recruits two contexts in those three rounds, which the context check needs (seeds 1-6 recruit 0-2 with the model
# as it is now).
RAN_EXIT_CODES = (0, 1)


def angle_difference_rad(a: float, b: float) -> float:
    return abs(math.atan2(math.sin(a - b), math.cos(a - b)))


class RecordThenPlot(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        cls._temp = tempfile.TemporaryDirectory()
        root = Path(cls._temp.name)
        cls.recording = root / "recording.jsonl"
        cls.sil_out = root / "sil"
        recorder = start_recorder(TELEMETRY_TOOL, int(DOMAIN_ID), DDS_CONFIG, cls.recording)
        try:
            cls.sil = subprocess.run(
                [SIL, "--scenario", "circuit", "--world", WORLD, "--seed", "4", "--max-rounds", "3", "--reproduce",
                 "1", "--telemetry", "--domain-id", DOMAIN_ID, "--dds-config", DDS_CONFIG, "--wait-for-subscribers", "15",
                 "--out", str(cls.sil_out)],
                capture_output=True, text=True, timeout=120)
        finally:
            cls.recorder_exit = stop_recorder(recorder)
        ran = cls.sil.returncode in RAN_EXIT_CODES
        cls.run_data = json.loads((cls.sil_out / "run-data.json").read_text()) if ran else None
        cls.result = json.loads((cls.sil_out / "result.json").read_text()) if ran else None

    @classmethod
    def tearDownClass(cls) -> None:
        cls._temp.cleanup()

    def setUp(self) -> None:
        self.assertIn(self.sil.returncode, RAN_EXIT_CODES, self.sil.stderr)
        self.assertEqual(self.recorder_exit, 0)

    def reproduction_after_s(self) -> float:
        learning_rounds = self.result["learning_rounds"]
        return self.result["rounds"][learning_rounds - 1]["sim_time_s"]

    def rebuilt(self) -> dict:
        return run_data_from_recording(self.recording, Path(WORLD), "circuit", 2, self.reproduction_after_s())

    def test_place_cells_are_the_runs(self) -> None:
        expected = self.run_data["place_cells"]
        got = self.rebuilt()["place_cells"]
        self.assertGreater(len(expected), 5)
        self.assertEqual([cell["index"] for cell in got], [cell["index"] for cell in expected])
        for want, have in zip(expected, got):
            with self.subTest(place_cell=want["index"]):
                self.assertLess(math.hypot(want["x_m"] - have["x_m"], want["y_m"] - have["y_m"]), POSITION_TOLERANCE_M)
                self.assertLess(angle_difference_rad(want["orientation_rad"], have["orientation_rad"]), 0.02)

    def test_contexts_are_the_runs(self) -> None:
        expected = self.run_data["contexts"]
        got = self.rebuilt()["contexts"]
        self.assertGreater(len(expected), 0)
        self.assertEqual([(c["index"], c["place_cell"], c["inhibits"]) for c in got],
                         [(c["index"], c["place_cell"], c["inhibits"]) for c in expected])
        self.assertEqual([c["changed_winner_steps"] > 0 for c in got],
                         [c["changed_winner_steps"] > 0 for c in expected])
        for want, have in zip(expected, got):
            self.assertLess(math.hypot(want["x_m"] - have["x_m"], want["y_m"] - have["y_m"]), POSITION_TOLERANCE_M)

    def test_corrections_and_trajectories_are_the_runs(self) -> None:
        rebuilt = self.rebuilt()
        self.assertEqual(len(rebuilt["corrections"]), len(self.run_data["corrections"]))
        for want, have in zip(self.run_data["corrections"], rebuilt["corrections"]):
            self.assertLess(math.hypot(want["x_m"] - have["x_m"], want["y_m"] - have["y_m"]), CORRECTION_TOLERANCE_M)
        for part in ("learning", "reproduction"):
            with self.subTest(trajectory=part):
                want, have = self.run_data["trajectories"][part], rebuilt["trajectories"][part]
                self.assertGreater(len(have), 10)
                self.assertLess(math.dist(want[-1], have[-1]), 0.1)
        # The world file says 0.3; the run wrote the float the simulator held, 0.30000001192092896.
        want_blocks, have_blocks = self.run_data["world"]["blocks"], rebuilt["world"]["blocks"]
        self.assertEqual([b["name"] for b in have_blocks], [b["name"] for b in want_blocks])
        for want, have in zip(want_blocks, have_blocks):
            self.assertEqual(have["colour"], want["colour"])
            for key in ("x_m", "y_m", "size_x_m", "size_y_m", "yaw_rad"):
                self.assertAlmostEqual(have[key], want[key], places=6, msg=key)

    def test_the_plot_command_draws_the_figures_from_the_recording(self) -> None:
        with tempfile.TemporaryDirectory() as out:
            plot = subprocess.run(
                [sys.executable, str(PLOT), "--recording", str(self.recording), "--world", WORLD, "--scenario",
                 "circuit", "--seed", "4", "--reproduction-after-s", str(self.reproduction_after_s()), "--out", out],
                capture_output=True, text=True, timeout=120)
            self.assertEqual(plot.returncode, 0, plot.stderr)
            for name in ("fig5_learning.png", "fig6_reproduction.png"):
                self.assertEqual((Path(out) / name).read_bytes()[:8], PNG_MAGIC, name)

    def test_a_recording_without_poses_is_a_clear_error(self) -> None:
        with tempfile.TemporaryDirectory() as out:
            no_poses = Path(out) / "no-poses.jsonl"
            no_poses.write_text("".join(line + "\n" for line in self.recording.read_text().splitlines()
                                        if '"rt/leash/true_pose"' not in line))
            plot = subprocess.run(
                [sys.executable, str(PLOT), "--recording", str(no_poses), "--world", WORLD, "--scenario", "circuit",
                 "--out", out], capture_output=True, text=True, timeout=120)
            self.assertEqual(plot.returncode, 2)
            self.assertIn("no rt/leash/true_pose sample", plot.stderr)


if __name__ == "__main__":
    unittest.main()
