"""leash's telemetry types declared for Eclipse's Python binding (PyPI cyclonedds), the way a peer that never saw
leash's IDL would write them from the ROS 2 .msg files (host/telemetry/msg/leash_msgs/, ROS 2's own for the std types): a uint8
where leash's IDL has octet, as rosidl maps it. Topic by topic, with the QoS of docs/telemetry.md."""

import math
from dataclasses import dataclass, fields, is_dataclass

from cyclonedds.core import Policy, Qos
from cyclonedds.idl import IdlStruct
from cyclonedds.idl import types as idl
from cyclonedds.util import duration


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
    radiation_type: idl.uint8  # leash's IDL has octet: the same byte on the wire, another XTypes kind
    field_of_view: idl.float32
    min_range: idl.float32
    max_range: idl.float32
    range: idl.float32


@dataclass
class Joy_(IdlStruct, typename="sensor_msgs::msg::dds_::Joy_"):
    header: Header_
    axes: idl.sequence[idl.float32]
    buttons: idl.sequence[idl.int32]


@dataclass
class Vector3_(IdlStruct, typename="geometry_msgs::msg::dds_::Vector3_"):
    x: idl.float64
    y: idl.float64
    z: idl.float64


@dataclass
class Twist_(IdlStruct, typename="geometry_msgs::msg::dds_::Twist_"):
    linear: Vector3_
    angular: Vector3_


@dataclass
class Pose2D_(IdlStruct, typename="geometry_msgs::msg::dds_::Pose2D_"):
    x: idl.float64
    y: idl.float64
    theta: idl.float64


@dataclass
class ModelState_(IdlStruct, typename="leash_msgs::msg::dds_::ModelState_"):
    header: Header_
    place_cell_count: idl.uint32
    place_cell_activities: idl.sequence[idl.float32, 256]
    raw_winner: idl.int32
    raw_winner_activity: idl.float32
    winner: idl.int32
    winner_activity: idl.float32
    theta_d: idl.float32
    heading: idl.float32
    active_context: idl.int32
    recognised_context: idl.int32
    active_context_inhibits: idl.uint32
    interaction: bool
    obstacle_ahead: bool
    gripper: idl.uint8
    similarity: idl.float32
    similarity_decreasing: idl.float32
    wrong_action: idl.float32
    wrong_winner: idl.int32
    any_wrong: bool
    new_correction: bool
    context_changed: bool
    vigilance: idl.float32
    recruit_couple: bool
    forward_speed: idl.float32
    turn_rate: idl.float32


@dataclass
class LearningCounts_(IdlStruct, typename="leash_msgs::msg::dds_::LearningCounts_"):
    header: Header_
    place_cells: idl.uint32
    contexts: idl.uint32
    corrections: idl.uint32
    place_cells_full: idl.uint32
    too_few_landmarks: idl.uint32
    no_panorama: idl.uint32
    contexts_full: idl.uint32


@dataclass
class PlaceCellRecruited_(IdlStruct, typename="leash_msgs::msg::dds_::PlaceCellRecruited_"):
    header: Header_
    place_cell: idl.int32
    heading: idl.float32
    active_context: idl.int32


@dataclass
class ContextRecruited_(IdlStruct, typename="leash_msgs::msg::dds_::ContextRecruited_"):
    header: Header_
    context: idl.int32
    raw_winner: idl.int32
    obstacle_ahead: bool
    gripper: idl.uint8


@dataclass
class CorrectionPhase_(IdlStruct, typename="leash_msgs::msg::dds_::CorrectionPhase_"):
    header: Header_
    started: bool
    phase: idl.uint32
    active_context: idl.int32
    winner: idl.int32


@dataclass
class TelemetryStats_(IdlStruct, typename="leash_msgs::msg::dds_::TelemetryStats_"):
    header: Header_
    streams_queued: idl.uint64
    streams_dropped: idl.uint64
    events_queued: idl.uint64
    events_dropped: idl.uint64
    write_errors: idl.uint64
    remote_received: idl.uint64
    remote_refused_out_of_range: idl.uint64
    remote_accepted: idl.uint64
    remote_ignored_stale: idl.uint64


EVENT_HISTORY = 256  # the publisher's depth for events (host/telemetry/dds_topics.hpp)

# What each class of topic promises: streams are every control step, best effort, no history; events reliable and
# kept for late joiners; states reliable, the latest kept for late joiners.
# The peer's stream readers keep all: Python takes more slowly than leash_sil publishes (about 100x real time), and
# the cache must hold what it has not taken yet.
STREAM = Qos(Policy.Reliability.BestEffort, Policy.History.KeepAll, Policy.Durability.Volatile)
RELIABLE = Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100))
EVENT = Qos(RELIABLE, Policy.History.KeepLast(EVENT_HISTORY), Policy.Durability.TransientLocal)
STATE = Qos(RELIABLE, Policy.History.KeepLast(1), Policy.Durability.TransientLocal)

TOPICS = {
    "rt/leash/model_state": (ModelState_, STREAM),
    "rt/leash/ultrasonic": (Range_, STREAM),
    "rt/leash/joy": (Joy_, STREAM),
    "rt/leash/cmd_vel": (Twist_, STREAM),
    "rt/leash/true_pose": (Pose2D_, STREAM),
    "rt/leash/learning_counts": (LearningCounts_, STATE),
    "rt/leash/telemetry_stats": (TelemetryStats_, STATE),
    "rt/leash/place_cell_recruited": (PlaceCellRecruited_, EVENT),
    "rt/leash/context_recruited": (ContextRecruited_, EVENT),
    "rt/leash/correction_phase": (CorrectionPhase_, EVENT),
}
STREAM_TOPICS = [topic for topic, (_, qos) in TOPICS.items() if qos is STREAM]
EVENT_TOPICS = [topic for topic, (_, qos) in TOPICS.items() if qos is EVENT]
STATE_TOPICS = [topic for topic, (_, qos) in TOPICS.items() if qos is STATE]
MESSAGE_TYPES = tuple(message_type for message_type, _ in TOPICS.values())


def as_recorded(value):
    """A sample as leash_telemetry records it in JSON: fields by name, sequences as lists, NaN as null."""
    if is_dataclass(value):
        return {field.name: as_recorded(getattr(value, field.name)) for field in fields(value)}
    if isinstance(value, (list, tuple)):
        return [as_recorded(item) for item in value]
    if isinstance(value, float) and math.isnan(value):
        return None
    return value
