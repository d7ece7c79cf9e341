"""The onboard runtime publishes: leash_runtime on its in-memory devices (compass 1.0 rad, range 2.0 m, the robot
standing still, no teacher) with telemetry on, and leash_telemetry echo in another process receiving it over
Cyclone DDS on loopback (domain id 121).

    ctest -R test_runtime_telemetry   (ctest sets the paths below)
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import tempfile
import unittest
from pathlib import Path

from runtime_support import runtime_report, write_runtime_config

RUNTIME = os.environ["LEASH_RUNTIME"]
TELEMETRY_TOOL = os.environ["LEASH_TELEMETRY_TOOL"]
DDS_CONFIG = os.environ["LEASH_DDS_LOOPBACK_CONFIG"]
DOMAIN_ID = 121
RATE_HZ = 20
RUN_S = 4


class RuntimeTelemetry(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        cls._temp = tempfile.TemporaryDirectory()
        root = Path(cls._temp.name)
        config = write_runtime_config(root, RATE_HZ, DOMAIN_ID, DDS_CONFIG)
        echo = subprocess.Popen(
            [TELEMETRY_TOOL, "echo", "--domain-id", str(DOMAIN_ID), "--dds-config", DDS_CONFIG, "--until-stdin-closes",
             "--timeout", "60"], stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            cls.runtime = subprocess.run([RUNTIME, "run", "--config", str(config), "--duration-s", str(RUN_S)],
                                         capture_output=True, text=True, timeout=60)
        finally:
            try:
                out, _ = echo.communicate(input="", timeout=30)
            except subprocess.TimeoutExpired:
                echo.kill()
                out, _ = echo.communicate()
        cls.messages: dict[str, list[dict]] = {}
        for line in out.splitlines():
            message = json.loads(line)
            cls.messages.setdefault(message["topic"], []).append(message["data"])
        cls.report = runtime_report(cls.runtime.stdout)

    @classmethod
    def tearDownClass(cls) -> None:
        cls._temp.cleanup()

    def test_the_runtime_ran(self) -> None:
        self.assertEqual(self.runtime.returncode, 0, self.runtime.stdout + self.runtime.stderr)
        self.assertGreaterEqual(int(self.report["steps"]), RUN_S * RATE_HZ * 3 // 4)

    def test_the_model_state_streams_at_the_control_rate(self) -> None:
        states = self.messages.get("rt/leash/model_state", [])
        # The subscriber matches within the first second; from then on every step arrives.
        self.assertGreaterEqual(len(states), (RUN_S - 1) * RATE_HZ)
        stamps_s = [s["header"]["stamp"]["sec"] + s["header"]["stamp"]["nanosec"] * 1e-9 for s in states]
        periods_s = [b - a for a, b in zip(stamps_s, stamps_s[1:])]
        self.assertTrue(all(period > 0.0 for period in periods_s))
        self.assertAlmostEqual(statistics.median(periods_s), 1.0 / RATE_HZ, delta=0.005)
        last = states[-1]
        self.assertEqual(last["header"]["frame_id"], "leash")
        self.assertAlmostEqual(last["heading"], 1.0, places=5)  # the in-memory compass
        self.assertFalse(last["interaction"])  # nobody teaches
        self.assertEqual(last["place_cell_count"], 0)  # so nothing is learned
        self.assertEqual(last["raw_winner"], -1)

    def test_the_sensors_and_the_command_stream(self) -> None:
        ranges = self.messages.get("rt/leash/ultrasonic", [])
        self.assertGreater(len(ranges), 0)
        self.assertAlmostEqual(ranges[-1]["range"], 2.0, places=5)  # the in-memory range finder
        commands = self.messages.get("rt/leash/cmd_vel", [])
        self.assertGreater(len(commands), 0)
        self.assertEqual(commands[-1]["angular"]["z"], 0.0)  # no place cell, no teacher: no turn
        self.assertGreater(len(self.messages.get("rt/leash/joy", [])), 0)

    def test_a_robot_publishes_no_true_pose(self) -> None:
        self.assertNotIn("rt/leash/true_pose", self.messages)

    def test_the_stats_count_every_step_and_no_drop(self) -> None:
        stats = self.messages.get("rt/leash/telemetry_stats", [])
        self.assertGreater(len(stats), 0)
        final = stats[-1]  # written at shutdown
        self.assertEqual(final["streams_queued"], int(self.report["steps"]))
        self.assertEqual(final["streams_dropped"], 0)
        self.assertEqual(int(self.report["telemetry_dropped"]), 0)


if __name__ == "__main__":
    unittest.main()
