"""An independent DDS stack reads leash's telemetry: Eclipse's Python binding (PyPI cyclonedds, with its own newer
Cyclone DDS inside) subscribes, as a ROS 2 tool would, to rt/leash/ultrasonic and rt/leash/cmd_vel while leash_sil
and then leash_runtime publish over loopback (domain ids 160 and 161).

The peer declares sensor_msgs/Range's radiation_type as ROS 2 does, uint8. A type with a uint8 used to kill the
publisher: Cyclone 0.10.2 asked the peer for its type objects, could not parse XTypes 1.3's uint8 kind, and
dereferenced NULL while handling the reply (docs/telemetry.md, "Peers with newer DDS"). leash's types carry no
type information now, so 0.10.2 matches by type name and never asks.

What the peer receives from leash_sil is checked against what leash_telemetry (leash's own Cyclone) records of the
same run.

    ctest -R test_independent_peer   (ctest sets the paths below; needs the venv of scripts/setup.sh)
"""

import json
import os
import subprocess
import tempfile
import time
import unittest
from dataclasses import dataclass
from pathlib import Path

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.idl import IdlStruct
from cyclonedds.idl import types as idl
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic

SIL = os.environ["LEASH_SIL"]
RUNTIME = os.environ["LEASH_RUNTIME"]
TELEMETRY_TOOL = os.environ["LEASH_TELEMETRY_TOOL"]
WORLD = os.environ["LEASH_WORLD"]
DDS_CONFIG = os.environ["LEASH_DDS_LOOPBACK_CONFIG"]
SIL_DOMAIN_ID = 160
RUNTIME_DOMAIN_ID = 161
RUNTIME_S = 4
RATE_HZ = 20
# leash_sil: 0 learned, 1 ran but not learned (two rounds do not teach the circuit); a signal is negative.
RAN_EXIT_CODES = (0, 1)


@dataclass
class Time_(IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: idl.int32
    nanosec: idl.uint32


@dataclass
class Header_(IdlStruct, typename="std_msgs::msg::dds_::Header_"):
    stamp: Time_
    frame_id: str


@dataclass
class Range_(IdlStruct, typename="sensor_msgs::msg::dds_::Range_"):
    header: Header_
    radiation_type: idl.uint8  # as ROS 2 declares it; leash's IDL has octet, the same byte on the wire
    field_of_view: idl.float32
    min_range: idl.float32
    max_range: idl.float32
    range: idl.float32


@dataclass
class Vector3_(IdlStruct, typename="geometry_msgs::msg::dds_::Vector3_"):
    x: idl.float64
    y: idl.float64
    z: idl.float64


@dataclass
class Twist_(IdlStruct, typename="geometry_msgs::msg::dds_::Twist_"):
    linear: Vector3_
    angular: Vector3_


class Peer:
    """Best-effort readers, as `ros2 topic echo` has by default for sensor data, on one domain."""

    def __init__(self, domain_id: int) -> None:
        qos = Qos(Policy.Reliability.BestEffort, Policy.History.KeepLast(1000), Policy.Durability.Volatile)
        self._participant = DomainParticipant(domain_id)
        self._readers = {
            "rt/leash/ultrasonic": DataReader(self._participant, Topic(self._participant, "rt/leash/ultrasonic", Range_),
                                              qos=qos),
            "rt/leash/cmd_vel": DataReader(self._participant, Topic(self._participant, "rt/leash/cmd_vel", Twist_),
                                           qos=qos),
        }
        self.samples: dict[str, list] = {topic: [] for topic in self._readers}

    def take(self) -> None:
        for topic, reader in self._readers.items():
            self.samples[topic].extend(sample for sample in reader.take(N=1000) if isinstance(sample, (Range_, Twist_)))

    def take_while(self, process: subprocess.Popen, timeout_s: float) -> None:
        """Takes until `process` ends, then once more for what was still on its way."""
        deadline = time.monotonic() + timeout_s
        while process.poll() is None and time.monotonic() < deadline:
            self.take()
            time.sleep(0.01)
        time.sleep(0.5)
        self.take()


def stamp_s(header: dict) -> float:
    return header["stamp"]["sec"] + header["stamp"]["nanosec"] * 1e-9


def as_recorded(sample) -> dict:
    """A sample of the peer as leash_telemetry records it (JSON; the floats of float32 fields widened alike)."""
    if isinstance(sample, Range_):
        return {"field_of_view": sample.field_of_view,
                "header": {"frame_id": sample.header.frame_id,
                           "stamp": {"nanosec": sample.header.stamp.nanosec, "sec": sample.header.stamp.sec}},
                "max_range": sample.max_range, "min_range": sample.min_range,
                "radiation_type": sample.radiation_type, "range": sample.range}
    return {"angular": {"x": sample.angular.x, "y": sample.angular.y, "z": sample.angular.z},
            "linear": {"x": sample.linear.x, "y": sample.linear.y, "z": sample.linear.z}}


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


def start_recorder(domain_id: int, out: Path) -> subprocess.Popen:
    return subprocess.Popen(
        [TELEMETRY_TOOL, "record", "--domain-id", str(domain_id), "--dds-config", DDS_CONFIG, "--out", str(out),
         "--until-stdin-closes", "--timeout", "120"],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def stop_recorder(recorder: subprocess.Popen, out: Path) -> dict[str, list[dict]]:
    try:
        recorder.communicate(input="", timeout=30)
    except subprocess.TimeoutExpired:
        recorder.kill()
        recorder.communicate()
    recorded: dict[str, list[dict]] = {}
    for line in out.read_text().splitlines():
        message = json.loads(line)
        recorded.setdefault(message["topic"], []).append(message["data"])
    return recorded


class SilWithAnIndependentPeer(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        os.environ["CYCLONEDDS_URI"] = Path(DDS_CONFIG).resolve().as_uri()
        cls._temp = tempfile.TemporaryDirectory()
        root = Path(cls._temp.name)
        peer = Peer(SIL_DOMAIN_ID)
        recorder = start_recorder(SIL_DOMAIN_ID, root / "recording.jsonl")
        try:
            # The recorder subscribes to every topic, so the run starts once it and the peer are matched.
            sil = subprocess.Popen(
                [SIL, "--scenario", "circuit", "--world", WORLD, "--seed", "1", "--max-rounds", "2", "--reproduce",
                 "0", "--telemetry", "--domain-id", str(SIL_DOMAIN_ID), "--dds-config", DDS_CONFIG,
                 "--wait-for-subscribers", "15", "--out", str(root / "sil")],
                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            peer.take_while(sil, timeout_s=120)
            if sil.poll() is None:
                sil.kill()
            cls.sil_output = "".join(sil.communicate())
            cls.sil_code = sil.returncode
        finally:
            cls.recorded = stop_recorder(recorder, root / "recording.jsonl")
        cls.peer = peer

    @classmethod
    def tearDownClass(cls) -> None:
        cls._temp.cleanup()

    def test_the_publisher_survives_the_peer(self) -> None:
        self.assertIn(self.sil_code, RAN_EXIT_CODES, self.sil_output)
        self.assertNotIn("invalid type object", self.sil_output)

    def test_the_peer_receives_what_the_recorder_does_with_the_same_values(self) -> None:
        # Both read best-effort and either may match a topic a moment after the run began, so each may lack a few
        # samples the other has; in order, nearly all must pair up with equal values.
        for topic in ("rt/leash/ultrasonic", "rt/leash/cmd_vel"):
            with self.subTest(topic=topic):
                recorded = self.recorded.get(topic, [])
                received = [as_recorded(sample) for sample in self.peer.samples[topic]]
                self.assertGreater(len(recorded), 500)  # two laps at 20 Hz
                paired = paired_in_order(received, recorded)
                self.assertGreaterEqual(paired, 0.98 * len(recorded))
                self.assertGreaterEqual(paired, 0.98 * len(received))

    def test_the_ranges_are_control_steps_in_order(self) -> None:
        ranges = [as_recorded(sample) for sample in self.peer.samples["rt/leash/ultrasonic"]]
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
        commands = [as_recorded(sample) for sample in self.peer.samples["rt/leash/cmd_vel"]]
        self.assertTrue(any(command["angular"]["z"] != 0.0 for command in commands))  # the circuit turns


class RuntimeWithAnIndependentPeer(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        os.environ["CYCLONEDDS_URI"] = Path(DDS_CONFIG).resolve().as_uri()
        cls._temp = tempfile.TemporaryDirectory()
        root = Path(cls._temp.name)
        config = root / "robot.yaml"
        config.write_text(f"""version: 1
devices: in_memory
camera:
  source: synthetic
control:
  rate_hz: {RATE_HZ}
memory:
  file: {root / "memory.leash"}
telemetry:
  enabled: true
  domain_id: {RUNTIME_DOMAIN_ID}
  cyclone_config: {DDS_CONFIG}
""")
        peer = Peer(RUNTIME_DOMAIN_ID)
        runtime = subprocess.Popen([RUNTIME, "run", "--config", str(config), "--duration-s", str(RUNTIME_S)],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        peer.take_while(runtime, timeout_s=60)
        if runtime.poll() is None:
            runtime.kill()
        cls.runtime_output = "".join(runtime.communicate())
        cls.runtime_code = runtime.returncode
        cls.peer = peer

    @classmethod
    def tearDownClass(cls) -> None:
        cls._temp.cleanup()

    def test_the_runtime_survives_the_peer_and_the_peer_hears_it(self) -> None:
        self.assertEqual(self.runtime_code, 0, self.runtime_output)
        ranges = self.peer.samples["rt/leash/ultrasonic"]
        commands = self.peer.samples["rt/leash/cmd_vel"]
        # Matched within the first second; from then on the control rate.
        self.assertGreaterEqual(len(ranges), (RUNTIME_S - 1) * RATE_HZ)
        self.assertGreaterEqual(len(commands), (RUNTIME_S - 1) * RATE_HZ)
        self.assertAlmostEqual(ranges[-1].range, 2.0, places=5)  # the in-memory range finder
        self.assertEqual(commands[-1].angular.z, 0.0)  # nothing learned, nobody teaching: no turn


if __name__ == "__main__":
    unittest.main()
