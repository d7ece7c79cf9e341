"""An independent DDS stack reads leash's telemetry: Eclipse's Python binding (PyPI cyclonedds, with its own newer
Cyclone DDS inside) subscribes to every topic, as a ROS 2 tool would, while leash_sil and then leash_runtime publish
over loopback (domain ids 160 and 161).

The peer declares its types from the .msg files, with uint8 where leash's IDL has octet (independent_types.py). A
type with a uint8 used to kill the publisher: Cyclone 0.10.2 asked the peer for its type objects, could not parse
XTypes 1.3's uint8 kind, and dereferenced NULL while handling the reply (docs/telemetry.md, "Peers with newer DDS").
leash's types carry no type information now, so 0.10.2 matches by type name and never asks.

What the peer receives from leash_sil is checked against what leash_telemetry (leash's own Cyclone) records of the
same run, and a second peer that joins in the middle of the run must get the events and the state it missed. The
other way, a Python publisher without credentials on rt/leash/remote_joy (domain id 163) is not heard by a runtime
taught remotely over DDS Security.

    ctest -R test_independent_peer   (ctest sets the paths below; needs the venv of scripts/setup.sh)
"""

import os
import subprocess
import tempfile
import time
import unittest
from pathlib import Path

from cyclonedds.core import Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic

from independent_types import (EVENT_TOPICS, MESSAGE_TYPES, RELIABLE, STATE_TOPICS, STREAM_TOPICS, TOPICS, Header_,
                               Joy_, Time_, as_recorded)
from runtime_support import runtime_report, write_runtime_config
from telemetry_recorder import read_recording, start_recorder, stop_recorder

SIL = os.environ["LEASH_SIL"]
RUNTIME = os.environ["LEASH_RUNTIME"]
TELEMETRY_TOOL = os.environ["LEASH_TELEMETRY_TOOL"]
WORLD = os.environ["LEASH_WORLD"]
DDS_CONFIG = os.environ["LEASH_DDS_LOOPBACK_CONFIG"]
MAKE_CREDENTIALS = os.environ["LEASH_MAKE_CREDENTIALS"]
SIL_DOMAIN_ID = 160
RUNTIME_DOMAIN_ID = 161
REMOTE_TELEMETRY_DOMAIN_ID = 162
REMOTE_TEACHING_DOMAIN_ID = 163
RUNTIME_S = 4
RATE_HZ = 20
# leash_sil: 0 learned, 1 ran but not learned (two rounds do not teach the circuit); a signal is negative.
RAN_EXIT_CODES = (0, 1)


class Peer:
    """A participant of its own with a reader on every topic, each with its topic's QoS."""

    def __init__(self, domain_id: int) -> None:
        self._participant = DomainParticipant(domain_id)
        self._readers = {topic: DataReader(self._participant, Topic(self._participant, topic, message_type), qos=qos)
                         for topic, (message_type, qos) in TOPICS.items()}
        self.samples: dict[str, list] = {topic: [] for topic in self._readers}

    def take(self) -> None:
        for topic, reader in self._readers.items():
            self.samples[topic].extend(as_recorded(sample) for sample in reader.take(N=1000)
                                       if isinstance(sample, MESSAGE_TYPES))


def take_while(peers: list, process: subprocess.Popen, timeout_s: float, on_take=None) -> None:
    """Takes until `process` ends, then once more for what was still on its way."""
    deadline = time.monotonic() + timeout_s
    while process.poll() is None and time.monotonic() < deadline:
        for peer in peers:
            peer.take()
        if on_take is not None:
            on_take()
        time.sleep(0.01)
    time.sleep(0.5)
    for peer in peers:
        peer.take()


def stamp_s(header: dict) -> float:
    return header["stamp"]["sec"] + header["stamp"]["nanosec"] * 1e-9


def paired_in_order(a: list, b: list, window: int = 50) -> int:
    """How many samples of `a` find an equal one in `b`, in order, each within `window` samples of the last pair."""
    paired = 0
    next_b = 0
    for sample in a:
        for offset in range(window):
            if next_b + offset < len(b) and b[next_b + offset] == sample:
                paired += 1
                next_b += offset + 1
                break
    return paired


class WithAPeer(unittest.TestCase):
    """A temporary folder for the run, and the loopback config for the peers (which read it from the environment)."""

    @classmethod
    def setUpClass(cls) -> None:
        os.environ["CYCLONEDDS_URI"] = Path(DDS_CONFIG).resolve().as_uri()
        cls._temp = tempfile.TemporaryDirectory()
        cls.root = Path(cls._temp.name)

    @classmethod
    def tearDownClass(cls) -> None:
        cls._temp.cleanup()


class SilWithAnIndependentPeer(WithAPeer):
    @classmethod
    def setUpClass(cls) -> None:
        super().setUpClass()
        root = cls.root
        cls.peer = Peer(SIL_DOMAIN_ID)
        cls.late = None
        peers = [cls.peer]

        def join_late() -> None:
            # Once a few events were published: they are what the late joiner must be given.
            if cls.late is None and len(cls.peer.samples["rt/leash/place_cell_recruited"]) >= 3:
                cls.late = Peer(SIL_DOMAIN_ID)
                cls.events_before_joining = len(cls.peer.samples["rt/leash/place_cell_recruited"])
                peers.append(cls.late)

        recorder = start_recorder(TELEMETRY_TOOL, SIL_DOMAIN_ID, DDS_CONFIG, root / "recording.jsonl")
        try:
            # The recorder subscribes to every topic, so the run starts once it and the peer are matched.
            sil = subprocess.Popen(
                [SIL, "--scenario", "circuit", "--world", WORLD, "--seed", "1", "--max-rounds", "2", "--reproduce",
                 "0", "--telemetry", "--domain-id", str(SIL_DOMAIN_ID), "--dds-config", DDS_CONFIG,
                 "--wait-for-subscribers", "15", "--out", str(root / "sil")],
                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            take_while(peers, sil, timeout_s=120, on_take=join_late)
            if sil.poll() is None:
                sil.kill()
            cls.sil_output = "".join(sil.communicate())
            cls.sil_code = sil.returncode
        finally:
            cls.recorder_exit = stop_recorder(recorder)
        cls.recorded = read_recording(root / "recording.jsonl")

    def test_the_publisher_survives_the_peer(self) -> None:
        self.assertIn(self.sil_code, RAN_EXIT_CODES, self.sil_output)
        self.assertEqual(self.recorder_exit, 0)
        self.assertNotIn("invalid type object", self.sil_output)

    def test_the_streams_reach_the_peer_as_the_recorder_gets_them(self) -> None:
        # Both read best-effort and either may match a topic a moment after the run began, so each may lack a few
        # samples the other has; in order, nearly all must pair up with equal values.
        for topic in STREAM_TOPICS:
            with self.subTest(topic=topic):
                recorded = self.recorded.get(topic, [])
                received = self.peer.samples[topic]
                self.assertGreater(len(recorded), 500)  # two laps at 20 Hz
                paired = paired_in_order(received, recorded)
                self.assertGreaterEqual(paired, 0.98 * len(recorded))
                self.assertGreaterEqual(paired, 0.98 * len(received))

    def test_every_event_and_the_last_state_reach_the_peer(self) -> None:
        for topic in EVENT_TOPICS:
            with self.subTest(topic=topic):
                self.assertEqual(self.peer.samples[topic], self.recorded.get(topic, []))
        self.assertGreater(len(self.peer.samples["rt/leash/place_cell_recruited"]), 3)
        self.assertGreater(len(self.peer.samples["rt/leash/correction_phase"]), 3)
        for topic in STATE_TOPICS:
            with self.subTest(topic=topic):
                self.assertGreater(len(self.peer.samples[topic]), 0)
                self.assertEqual(self.peer.samples[topic][-1], self.recorded[topic][-1])

    def test_a_late_joiner_gets_the_events_and_the_state_it_missed(self) -> None:
        self.assertIsNotNone(self.late, "the run ended before three place cells were recruited")
        for topic in EVENT_TOPICS:
            with self.subTest(topic=topic):
                self.assertEqual(self.late.samples[topic], self.recorded.get(topic, []))
        for topic in STATE_TOPICS:
            with self.subTest(topic=topic):
                self.assertEqual(self.late.samples[topic][-1], self.recorded[topic][-1])
        # Streams keep no history: the late joiner has the steps from its arrival on only.
        first_late_s = stamp_s(self.late.samples["rt/leash/model_state"][0]["header"])
        first_s = stamp_s(self.recorded["rt/leash/model_state"][0]["header"])
        self.assertGreater(first_late_s, first_s)
        self.assertGreaterEqual(self.events_before_joining, 3)

    def test_the_ranges_are_control_steps_in_order(self) -> None:
        ranges = self.peer.samples["rt/leash/ultrasonic"]
        self.assertGreater(len(ranges), 500)
        stamps_s = [stamp_s(sample["header"]) for sample in ranges]
        for earlier, later in zip(stamps_s, stamps_s[1:]):
            steps = (later - earlier) * RATE_HZ  # sim time: whole control steps apart, one unless one was lost
            self.assertGreaterEqual(round(steps), 1)
            self.assertAlmostEqual(steps, round(steps), delta=1e-4)
        for sample in ranges:
            self.assertEqual(sample["header"]["frame_id"], "leash")
            self.assertLessEqual(sample["min_range"], sample["range"])
            self.assertLessEqual(sample["range"], sample["max_range"])
        self.assertTrue(any(command["angular"]["z"] != 0.0 for command in self.peer.samples["rt/leash/cmd_vel"]))


class RuntimeWithAnIndependentPeer(WithAPeer):
    @classmethod
    def setUpClass(cls) -> None:
        super().setUpClass()
        root = cls.root
        config = write_runtime_config(root, RATE_HZ, RUNTIME_DOMAIN_ID, DDS_CONFIG)
        cls.peer = Peer(RUNTIME_DOMAIN_ID)
        runtime = subprocess.Popen([RUNTIME, "run", "--config", str(config), "--duration-s", str(RUNTIME_S)],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        take_while([cls.peer], runtime, timeout_s=60)
        if runtime.poll() is None:
            runtime.kill()
        cls.runtime_output = "".join(runtime.communicate())
        cls.runtime_code = runtime.returncode

    def test_the_runtime_survives_the_peer_and_the_peer_hears_it(self) -> None:
        self.assertEqual(self.runtime_code, 0, self.runtime_output)
        # Matched within the first second; from then on the control rate.
        for topic in ("rt/leash/model_state", "rt/leash/ultrasonic", "rt/leash/joy", "rt/leash/cmd_vel"):
            with self.subTest(topic=topic):
                self.assertGreaterEqual(len(self.peer.samples[topic]), (RUNTIME_S - 1) * RATE_HZ)
        self.assertEqual(self.peer.samples["rt/leash/true_pose"], [])  # a robot knows no true pose
        self.assertAlmostEqual(self.peer.samples["rt/leash/ultrasonic"][-1]["range"], 2.0, places=5)  # in-memory
        self.assertEqual(self.peer.samples["rt/leash/cmd_vel"][-1]["angular"]["z"], 0.0)  # nothing learned: no turn
        self.assertAlmostEqual(self.peer.samples["rt/leash/model_state"][-1]["heading"], 1.0, places=5)  # compass
        stats = self.peer.samples["rt/leash/telemetry_stats"]
        self.assertGreater(len(stats), 0)
        self.assertEqual(stats[-1]["streams_dropped"], 0)
        self.assertEqual(self.peer.samples["rt/leash/learning_counts"][-1]["place_cells"], 0)


class UncredentialedRemoteTeacher(WithAPeer):
    def test_a_publisher_without_credentials_is_not_heard(self) -> None:
        root = self.root
        subprocess.run(["/bin/bash", MAKE_CREDENTIALS, str(root / "credentials")], check=True, timeout=60,
                       capture_output=True)
        config = write_runtime_config(root, RATE_HZ, REMOTE_TELEMETRY_DOMAIN_ID, DDS_CONFIG,
                                      remote_teaching=(root / "credentials", REMOTE_TEACHING_DOMAIN_ID))
        runtime = subprocess.Popen([RUNTIME, "run", "--config", str(config), "--duration-s", str(RUNTIME_S)],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        # A plain participant on the teaching domain, writing a hard turn at the control rate while the runtime
        # runs: the secure participant neither matches it nor takes what it sends.
        participant = DomainParticipant(REMOTE_TEACHING_DOMAIN_ID)
        writer = DataWriter(participant, Topic(participant, "rt/leash/remote_joy", Joy_), qos=Qos(RELIABLE))
        written = 0
        deadline = time.monotonic() + 60
        while runtime.poll() is None and time.monotonic() < deadline:
            now_ns = time.time_ns()
            writer.write(Joy_(header=Header_(stamp=Time_(sec=now_ns // 10**9, nanosec=now_ns % 10**9),
                                             frame_id="teacher"), axes=[0.8, 0.0, 0.0, 0.0], buttons=[0] * 16))
            written += 1
            time.sleep(1.0 / RATE_HZ)
        if runtime.poll() is None:
            runtime.kill()
        output = "".join(runtime.communicate())
        ever_matched = writer.get_publication_matched_status().total_count
        self.assertEqual(runtime.returncode, 0, output)
        self.assertGreater(written, (RUNTIME_S - 1) * RATE_HZ)
        report = runtime_report(output)
        self.assertEqual(report["remote_matched_writers"], "0", output)
        self.assertEqual(report["remote_received"], "0", output)
        self.assertEqual(report["taught_steps"], "0", output)
        self.assertEqual(ever_matched, 0)  # not even the runtime's telemetry, which is on another domain


if __name__ == "__main__":
    unittest.main()
