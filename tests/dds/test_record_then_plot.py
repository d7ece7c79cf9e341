"""Record then plot: leash_sil publishes a short circuit run over Cyclone DDS on loopback, leash_telemetry records
it in two other processes, as MCAP and as JSON lines, and leash_plot draws the figures from either recording. The
place cells, contexts and corrections rebuilt from each must be the ones the run itself wrote to run-data.json.
The MCAP file is read by PyPI's mcap and mcap-ros2-support, a reader leash did not write: ROS 2 profile, a channel,
a ros2msg schema and a CDR payload per topic, an index to seek by, every CRC right, and the values decoded from it
those the JSON recorder received through leash's own Cyclone types.

    ctest -R test_record_then_plot   (ctest sets the paths below and runs it with the venv's python; domain id 120)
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
from mcap.reader import NonSeekingReader, make_reader  # noqa: E402
from mcap_ros2.decoder import DecoderFactory  # noqa: E402
from recording import as_data, run_data_from_recording  # noqa: E402
from telemetry_recorder import read_recording, start_recorder, stop_recorder  # noqa: E402  (the tool's folder is only known at run time)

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
# Each topic's ROS 2 type, as the MCAP schemas name them.
ROS2_TYPES = {
    "rt/leash/model_state": "leash_msgs/msg/ModelState",
    "rt/leash/learning_counts": "leash_msgs/msg/LearningCounts",
    "rt/leash/ultrasonic": "sensor_msgs/msg/Range",
    "rt/leash/joy": "sensor_msgs/msg/Joy",
    "rt/leash/cmd_vel": "geometry_msgs/msg/Twist",
    "rt/leash/true_pose": "geometry_msgs/msg/Pose2D",
    "rt/leash/place_cell_recruited": "leash_msgs/msg/PlaceCellRecruited",
    "rt/leash/context_recruited": "leash_msgs/msg/ContextRecruited",
    "rt/leash/correction_phase": "leash_msgs/msg/CorrectionPhase",
    "rt/leash/telemetry_stats": "leash_msgs/msg/TelemetryStats",
}
# Reliable (event and state QoS): every sample reaches every matched reader.
RELIABLE_TOPICS = ("rt/leash/learning_counts", "rt/leash/place_cell_recruited", "rt/leash/context_recruited",
                   "rt/leash/correction_phase", "rt/leash/telemetry_stats")


def angle_difference_rad(a: float, b: float) -> float:
    return abs(math.atan2(math.sin(a - b), math.cos(a - b)))


class RecordThenPlot(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        cls._temp = tempfile.TemporaryDirectory()
        root = Path(cls._temp.name)
        cls.recordings = {"mcap": root / "recording.mcap", "jsonl": root / "recording.jsonl"}
        cls.sil_out = root / "sil"
        recorders = [start_recorder(TELEMETRY_TOOL, int(DOMAIN_ID), DDS_CONFIG, path) for path in cls.recordings.values()]
        try:
            cls.sil = subprocess.run(
                [SIL, "--scenario", "circuit", "--world", WORLD, "--seed", "4", "--max-rounds", "3", "--reproduce",
                 "1", "--telemetry", "--domain-id", DOMAIN_ID, "--dds-config", DDS_CONFIG, "--wait-for-subscribers", "15",
                 "--out", str(cls.sil_out)],
                capture_output=True, text=True, timeout=120)
        finally:
            cls.recorder_exits = [stop_recorder(recorder) for recorder in recorders]
        ran = cls.sil.returncode in RAN_EXIT_CODES
        cls.run_data = json.loads((cls.sil_out / "run-data.json").read_text()) if ran else None
        cls.result = json.loads((cls.sil_out / "result.json").read_text()) if ran else None

    @classmethod
    def tearDownClass(cls) -> None:
        cls._temp.cleanup()

    def setUp(self) -> None:
        self.assertIn(self.sil.returncode, RAN_EXIT_CODES, self.sil.stderr)
        self.assertEqual(self.recorder_exits, [0, 0])

    def reproduction_after_s(self) -> float:
        learning_rounds = self.result["learning_rounds"]
        return self.result["rounds"][learning_rounds - 1]["sim_time_s"]

    def rebuilt(self, recording_format: str) -> dict:
        return run_data_from_recording(self.recordings[recording_format], Path(WORLD), "circuit", 2,
                                       self.reproduction_after_s())

    def test_each_recording_rebuilds_the_same_run(self) -> None:
        self.assertEqual(self.rebuilt("mcap"), self.rebuilt("jsonl"))

    def test_place_cells_are_the_runs(self) -> None:
        expected = self.run_data["place_cells"]
        got = self.rebuilt("mcap")["place_cells"]
        self.assertGreater(len(expected), 5)
        self.assertEqual([cell["index"] for cell in got], [cell["index"] for cell in expected])
        for want, have in zip(expected, got):
            with self.subTest(place_cell=want["index"]):
                self.assertLess(math.hypot(want["x_m"] - have["x_m"], want["y_m"] - have["y_m"]), POSITION_TOLERANCE_M)
                self.assertLess(angle_difference_rad(want["orientation_rad"], have["orientation_rad"]), 0.02)

    def test_contexts_are_the_runs(self) -> None:
        expected = self.run_data["contexts"]
        got = self.rebuilt("mcap")["contexts"]
        self.assertGreater(len(expected), 0)
        self.assertEqual([(c["index"], c["place_cell"], c["inhibits"]) for c in got],
                         [(c["index"], c["place_cell"], c["inhibits"]) for c in expected])
        # The recording's count is the looser one (host/plots/recording.py): every context the simulator says
        # changed the winner, the recording says so too.
        for want, have in zip(expected, got):
            if want["changed_winner_steps"] > 0:
                self.assertGreater(have["changed_winner_steps"], 0)
        for want, have in zip(expected, got):
            self.assertLess(math.hypot(want["x_m"] - have["x_m"], want["y_m"] - have["y_m"]), POSITION_TOLERANCE_M)

    def test_corrections_and_trajectories_are_the_runs(self) -> None:
        rebuilt = self.rebuilt("mcap")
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

    def test_the_plot_command_draws_the_figures_from_either_recording(self) -> None:
        for recording_format, recording in self.recordings.items():
            with self.subTest(recording_format), tempfile.TemporaryDirectory() as out:
                plot = subprocess.run(
                    [sys.executable, str(PLOT), "--recording", str(recording), "--world", WORLD, "--scenario",
                     "circuit", "--seed", "4", "--reproduction-after-s", str(self.reproduction_after_s()), "--out",
                     out], capture_output=True, text=True, timeout=120)
                self.assertEqual(plot.returncode, 0, plot.stderr)
                for name in ("fig5_learning.png", "fig6_reproduction.png"):
                    self.assertEqual((Path(out) / name).read_bytes()[:8], PNG_MAGIC, name)

    def mcap_reader(self, stream):
        return make_reader(stream, validate_crcs=True, decoder_factories=[DecoderFactory()])

    def test_the_mcap_recording_is_a_ros2_bag_with_a_channel_and_schema_per_topic(self) -> None:
        recorded = read_recording(self.recordings["jsonl"])
        with self.recordings["mcap"].open("rb") as stream:
            reader = self.mcap_reader(stream)
            self.assertEqual(reader.get_header().profile, "ros2")
            summary = reader.get_summary()
        channels = {channel.metadata["dds_topic"]: channel for channel in summary.channels.values()}
        self.assertEqual(sorted(channels), sorted(ROS2_TYPES))
        for topic, channel in channels.items():
            with self.subTest(topic):
                schema = summary.schemas[channel.schema_id]
                self.assertEqual(channel.topic, topic[len("rt"):])  # rt/leash/x is /leash/x to ROS 2
                self.assertEqual(channel.message_encoding, "cdr")
                self.assertEqual((schema.name, schema.encoding), (ROS2_TYPES[topic], "ros2msg"))
                # Both recorders were matched before the run began (it waits for subscribers), so both got
                # every sample of the reliable topics; a best-effort stream may lose one on loopback.
                counted = summary.statistics.channel_message_counts.get(channel.id, 0)
                if topic in RELIABLE_TOPICS:
                    self.assertEqual(counted, len(recorded[topic]))
                else:
                    self.assertGreaterEqual(counted, 0.99 * len(recorded[topic]))
        self.assertEqual(summary.statistics.message_count, sum(summary.statistics.channel_message_counts.values()))
        self.assertGreaterEqual(len(summary.chunk_indexes), 2)

    def test_the_values_decoded_from_mcap_are_those_the_json_recorder_received(self) -> None:
        recorded = read_recording(self.recordings["jsonl"])
        decoded: dict[str, list] = {}
        with self.recordings["mcap"].open("rb") as stream:
            for _, channel, message, value in self.mcap_reader(stream).iter_decoded_messages(log_time_order=False):
                # The encapsulation header: CDR little endian, then options (their low bits count the padding).
                self.assertEqual(message.data[:2], b"\x00\x01")
                decoded.setdefault(channel.metadata["dds_topic"], []).append(as_data(value))
        for topic in RELIABLE_TOPICS:
            with self.subTest(topic):
                self.assertEqual(decoded[topic], recorded[topic])
        # Stream samples carry the step's time: pair them by it.
        for topic in ("rt/leash/model_state", "rt/leash/ultrasonic", "rt/leash/joy"):
            with self.subTest(topic):
                def stamp(sample: dict) -> tuple[int, int]:
                    return sample["header"]["stamp"]["sec"], sample["header"]["stamp"]["nanosec"]
                by_stamp = {stamp(sample): sample for sample in recorded[topic]}
                paired = [sample for sample in decoded[topic] if stamp(sample) in by_stamp]
                self.assertGreaterEqual(len(paired), 0.99 * len(recorded[topic]))
                for sample in paired:
                    self.assertEqual(sample, by_stamp[stamp(sample)])

    def test_an_mcap_cut_after_its_first_chunk_still_plots_what_it_holds(self) -> None:
        with self.recordings["mcap"].open("rb") as stream:
            first = sorted(self.mcap_reader(stream).get_summary().chunk_indexes, key=lambda c: c.chunk_start_offset)[0]
        end = first.chunk_start_offset + first.chunk_length + first.message_index_length
        with tempfile.TemporaryDirectory() as out:
            cut = Path(out) / "cut.mcap"
            cut.write_bytes(self.recordings["mcap"].read_bytes()[:end])
            with cut.open("rb") as stream:
                in_first_chunk = 0
                try:
                    for _ in NonSeekingReader(stream).iter_messages(log_time_order=False):
                        in_first_chunk += 1
                except Exception:  # noqa: BLE001  the cut file ends without a summary, as a killed recorder's
                    pass
            self.assertGreater(in_first_chunk, 100)
            plot = subprocess.run(
                [sys.executable, str(PLOT), "--recording", str(cut), "--world", WORLD, "--scenario", "circuit",
                 "--out", out], capture_output=True, text=True, timeout=120)
            self.assertEqual(plot.returncode, 0, plot.stderr)
            self.assertIn(f"using its first {in_first_chunk} messages", plot.stderr)
            self.assertEqual((Path(out) / "fig5_learning.png").read_bytes()[:8], PNG_MAGIC)

    def test_a_recording_without_poses_is_a_clear_error(self) -> None:
        with tempfile.TemporaryDirectory() as out:
            no_poses = Path(out) / "no-poses.jsonl"
            no_poses.write_text("".join(line + "\n" for line in self.recordings["jsonl"].read_text().splitlines()
                                        if '"rt/leash/true_pose"' not in line))
            plot = subprocess.run(
                [sys.executable, str(PLOT), "--recording", str(no_poses), "--world", WORLD, "--scenario", "circuit",
                 "--out", out], capture_output=True, text=True, timeout=120)
            self.assertEqual(plot.returncode, 2)
            self.assertIn("no rt/leash/true_pose sample", plot.stderr)


if __name__ == "__main__":
    unittest.main()
