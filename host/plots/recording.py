"""Turn a telemetry recording (`leash_telemetry record`: MCAP, or one JSON line per sample) into the run-data
document of docs/figures.md, so that leash_plot draws the same figures from a recording as from a SIL run.

What a recording holds and how each part of the run data is rebuilt from it:

- trajectories: the simulator's true pose (rt/leash/true_pose). Pose2D has no stamp, so each pose takes the
  simulated time of the model_state written just before it (the publisher writes one control step's stream
  topics one after the other; the recorder keeps each sample's DDS source timestamp). Poses before
  `reproduction_after_s` are the learning trajectory, the rest the reproduction.
- place cells: one per rt/leash/place_cell_recruited event, placed at the true pose of the event's step. A couple
  follows the heading until the interaction that recruited it ends and keeps it from then on
  (firmware/model/couples.hpp), so its orientation is the heading of the first step without an interaction after
  the event (the last recorded heading when the recording ends first).
- contexts: one per rt/leash/context_recruited event, at the pose of its step, attached to the event's raw winner;
  `inhibits` is the last active_context_inhibits seen while it was active (its inhibitions change only then);
  `changed_winner_steps` counts the reproduction steps where it was active without an interaction and the winner
  was not the raw winner. The simulator counts fewer: only the steps where the winner is not the one that would
  win without the context, and points another way (sim/runner/sil_scenario.cpp); the telemetry carries neither.
- corrections: one per rt/leash/correction_phase start, at the pose of its step. A recording knows no rounds:
  their `round` is 0.
- world: from the world file the simulator ran (its room size and blocks, docs/world-format.md).

Best-effort samples the publisher dropped (it counts them) leave gaps: an event then takes the nearest pose in
time, a few centimetres away at the robot's speeds.
"""

from __future__ import annotations

import bisect
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import yaml


class RecordingError(Exception):
    """Bad input: the message names the file and the line or key, and is all the user sees."""


def _stamp_s(header: dict) -> float:
    stamp = header["stamp"]
    return float(stamp["sec"]) + float(stamp["nanosec"]) * 1e-9


@dataclass
class _Recording:
    model_states: list[tuple[int, dict]] = field(default_factory=list)  # (source time ns, data)
    poses: list[tuple[int, dict]] = field(default_factory=list)
    place_cells: list[dict] = field(default_factory=list)
    contexts: list[dict] = field(default_factory=list)
    phases: list[dict] = field(default_factory=list)


_TOPICS = {
    "rt/leash/model_state": "model_states",
    "rt/leash/true_pose": "poses",
    "rt/leash/place_cell_recruited": "place_cells",
    "rt/leash/context_recruited": "contexts",
    "rt/leash/correction_phase": "phases",
}


MCAP_MAGIC = b"\x89MCAP0\r\n"


def _json_lines_samples(path: Path):
    """(DDS topic, source time ns, data) of each line of a JSON lines recording."""
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise RecordingError(f"cannot read '{path}': {error}") from None
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            message = json.loads(line)
            yield message["topic"], int(message["source_time_ns"]), message["data"]
        except (json.JSONDecodeError, KeyError, TypeError, ValueError) as error:
            raise RecordingError(f"'{path}' line {number}: not a leash_telemetry record line ({error})") from None


def as_data(value):
    """A decoded ROS 2 message as the JSON lines hold it: fields by name, arrays as lists, NaN as None."""
    if hasattr(value, "__slots__") and not isinstance(value, (str, bytes)):
        return {name: as_data(getattr(value, name)) for name in value.__slots__}
    if isinstance(value, (list, tuple, bytes)):
        return [as_data(item) for item in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _mcap_samples(path: Path):
    """(DDS topic, source time ns, data) of each message of an MCAP recording, decoded by PyPI's mcap-ros2-support
    (in the venv scripts/setup.sh makes: run leash_plot with build/venv/bin/python for MCAP)."""
    try:
        from mcap.exceptions import McapError
        from mcap.reader import NonSeekingReader, make_reader
        from mcap_ros2.decoder import DecoderFactory
    except ImportError:
        raise RecordingError(f"'{path}' is MCAP, which needs PyPI's mcap and mcap-ros2-support: run leash_plot with "
                             "build/venv/bin/python (scripts/setup.sh installs them there)") from None
    read = 0
    try:
        with path.open("rb") as stream:
            # A finished recording ends with the magic and is read through its index; one whose recorder was
            # killed has complete chunks (it writes one a second) and no summary, and is read from the start.
            stream.seek(-len(MCAP_MAGIC), 2)
            finished = stream.read() == MCAP_MAGIC
            stream.seek(0)
            reader = (make_reader if finished else NonSeekingReader)(stream, decoder_factories=[DecoderFactory()])
            for _, channel, message, decoded in reader.iter_decoded_messages(log_time_order=False):
                topic = channel.metadata.get("dds_topic", "rt" + channel.topic)
                yield topic, int(message.publish_time), as_data(decoded)
                read += 1
    except OSError as error:
        raise RecordingError(f"cannot read '{path}': {error}") from None
    except (McapError, ValueError, KeyError, EOFError) as error:
        reason = str(error) or type(error).__name__  # mcap's EndOfFile says nothing of itself
        if read == 0:
            raise RecordingError(f"'{path}' is not a readable MCAP recording: {reason}") from None
        print(f"leash_plot: '{path}' ends early ({reason}): using its first {read} messages", file=sys.stderr)


def _read_recording(path: Path) -> _Recording:
    try:
        with path.open("rb") as stream:
            is_mcap = stream.read(len(MCAP_MAGIC)) == MCAP_MAGIC
    except OSError as error:
        raise RecordingError(f"cannot read '{path}': {error}") from None
    recording = _Recording()
    for topic, source_time_ns, data in (_mcap_samples(path) if is_mcap else _json_lines_samples(path)):
        kind = _TOPICS.get(topic)
        if kind in ("model_states", "poses"):
            getattr(recording, kind).append((source_time_ns, data))
        elif kind is not None:
            getattr(recording, kind).append(data)
    if not recording.poses:
        raise RecordingError(f"'{path}' holds no rt/leash/true_pose sample: only the simulator publishes the true "
                             "pose, and the figures need it")
    return recording


class _PoseTimeline:
    """The true pose against simulated time."""

    def __init__(self, recording: _Recording) -> None:
        states = sorted(recording.model_states, key=lambda item: item[0])
        state_times_ns = [source for source, _ in states]
        pairs = []
        for source, pose in recording.poses:
            i = bisect.bisect_right(state_times_ns, source) - 1
            if i >= 0:
                pairs.append((_stamp_s(states[i][1]["header"]), pose))
        if not pairs:
            raise RecordingError("no true pose follows a model_state in the recording: cannot tell their times")
        pairs.sort(key=lambda item: item[0])
        self.times_s = [time_s for time_s, _ in pairs]
        self.xy_m = [(float(pose["x"]), float(pose["y"])) for _, pose in pairs]

    def at(self, time_s: float) -> tuple[float, float]:
        i = bisect.bisect_left(self.times_s, time_s)
        candidates = [j for j in (i - 1, i) if 0 <= j < len(self.times_s)]
        nearest = min(candidates, key=lambda j: abs(self.times_s[j] - time_s))
        return self.xy_m[nearest]


def _world_document(path: Path) -> dict:
    try:
        world = yaml.safe_load(path.read_text(encoding="utf-8"))
        room = world["room"]
        blocks = [{"name": str(block["name"]), "colour": [int(c) for c in block["colour"]],
                   "x_m": float(block["x_m"]), "y_m": float(block["y_m"]),
                   "size_x_m": float(block.get("size_x_m", 0.3)), "size_y_m": float(block.get("size_y_m", 0.3)),
                   "yaw_rad": math.radians(float(block.get("yaw_deg", 0.0)))}
                  for block in world.get("blocks") or []]
        return {"room_width_m": float(room["width_m"]), "room_depth_m": float(room["depth_m"]), "blocks": blocks}
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as error:
        raise RecordingError(f"cannot read the world file '{path}': {error}") from None
    except (KeyError, TypeError, ValueError) as error:
        raise RecordingError(f"'{path}' is not a world file (docs/world-format.md): {error!r}") from None


def run_data_from_recording(recording_path: Path, world_path: Path, scenario: str, seed: int,
                            reproduction_after_s: float | None) -> dict:
    """The run-data document (docs/figures.md) a SIL run would have written, rebuilt from a recording."""
    recording = _read_recording(recording_path)
    timeline = _PoseTimeline(recording)

    def reproducing(time_s: float) -> bool:
        return reproduction_after_s is not None and time_s >= reproduction_after_s

    states = [state for _, state in sorted(recording.model_states, key=lambda item: item[0])]
    state_times_s = [_stamp_s(state["header"]) for state in states]

    def orientation_after(time_s: float) -> float:
        for state in states[bisect.bisect_right(state_times_s, time_s):]:
            if not state["interaction"]:
                return float(state["heading"])
        return float(states[-1]["heading"])

    inhibits_by_context: dict[int, int] = {}
    changed_winner_steps: dict[int, int] = {}
    for state in states:
        winner, active = int(state["winner"]), int(state["active_context"])
        if active >= 0:
            inhibits_by_context[active] = int(state["active_context_inhibits"])
            if (reproducing(_stamp_s(state["header"])) and not state["interaction"]
                    and winner != int(state["raw_winner"])):
                changed_winner_steps[active] = changed_winner_steps.get(active, 0) + 1

    place_cells = []
    for event in sorted(recording.place_cells, key=lambda e: int(e["place_cell"])):
        index = int(event["place_cell"])
        x_m, y_m = timeline.at(_stamp_s(event["header"]))
        place_cells.append({"index": index, "x_m": x_m, "y_m": y_m,
                            "orientation_rad": orientation_after(_stamp_s(event["header"]))})
    known_cells = {cell["index"] for cell in place_cells}
    contexts = []
    for event in sorted(recording.contexts, key=lambda e: int(e["context"])):
        index = int(event["context"])
        x_m, y_m = timeline.at(_stamp_s(event["header"]))
        raw_winner = int(event["raw_winner"])
        contexts.append({"index": index, "x_m": x_m, "y_m": y_m,
                         "place_cell": raw_winner if raw_winner in known_cells else -1,
                         "inhibits": inhibits_by_context.get(index, 0),
                         "changed_winner_steps": changed_winner_steps.get(index, 0)})
    corrections = []
    for event in recording.phases:
        if event["started"]:
            x_m, y_m = timeline.at(_stamp_s(event["header"]))
            corrections.append({"round": 0, "x_m": x_m, "y_m": y_m})

    learning = [list(xy) for t, xy in zip(timeline.times_s, timeline.xy_m) if not reproducing(t)]
    reproduction = [list(xy) for t, xy in zip(timeline.times_s, timeline.xy_m) if reproducing(t)]
    return {"scenario": scenario, "seed": seed, "world": _world_document(world_path), "place_cells": place_cells,
            "contexts": contexts, "trajectories": {"learning": learning, "reproduction": reproduction},
            "corrections": corrections}
