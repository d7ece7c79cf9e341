"""What both cantools cross-checks share: running the C++ tool can_codec_frames, and spreading values over the whole
range of every signal of a DBC message (its ends, every raw value of a small range, an even spread of a large one,
off the raw grid by up to 0.4 steps so rounding is exercised)."""

import json
import os
import struct
import subprocess
import sys

try:
    import cantools  # noqa: F401  (imported here so both checks fail the same clear way without it)
except ImportError:
    sys.exit(f"cantools is not installed for {sys.executable}: scripts/setup.sh makes build/venv with it")

TOOL_TIMEOUT_S = 120
# A range with at most this many raw values is covered value by value, a larger one by this many spread values.
EVERY_RAW_VALUE_UP_TO = 600
SPREAD_COUNT = 301

FLOAT32_VALUES = [0.0, -0.0, 1.0, -1.0, 0.5, 1.5, -2.25, 0.1, -0.1, 3.14159, 12.5, -1000.75, 123456.78, 1e-3,
                  -7.5e-5, 1e10, 1.1754944e-38, 1e-45, 3.4028234e38, -3.4028234e38]


def environment(name):
    value = os.environ.get(name)
    if not value:
        sys.exit(f"{name} is not set: run this check through ctest")
    return value


def run_tool(tool, command, requests=()):
    """One run of can_codec_frames over JSON lines; its JSON lines back."""
    text = "".join(json.dumps(request) + "\n" for request in requests)
    completed = subprocess.run([tool, command], input=text, capture_output=True, text=True, timeout=TOOL_TIMEOUT_S,
                               check=False)
    if completed.returncode != 0:
        raise AssertionError(f"can_codec_frames {command} failed ({completed.returncode}): {completed.stderr}")
    return [json.loads(line) for line in completed.stdout.splitlines() if line]


def float32(value):
    return struct.unpack("<f", struct.pack("<f", value))[0]


def _float32_step(value, toward_lower):
    bits = struct.unpack("<I", struct.pack("<f", value))[0]
    if value == 0.0:
        return -1e-45 if toward_lower else 1e-45
    grows = (value > 0) != toward_lower
    return struct.unpack("<f", struct.pack("<I", bits + 1 if grows else bits - 1))[0]


def float32_within(value, minimum, maximum):
    """The float32 nearest `value` that lies in [minimum, maximum]."""
    result = float32(value)
    while result > maximum:
        result = _float32_step(result, toward_lower=True)
    while result < minimum:
        result = _float32_step(result, toward_lower=False)
    return result


def field_raw_range(signal):
    if signal.is_signed:
        return -(1 << (signal.length - 1)), (1 << (signal.length - 1)) - 1
    return 0, (1 << signal.length) - 1


def raw_range(signal):
    """The DBC's [minimum|maximum] in raw units; the whole field when the DBC leaves the signal unbounded."""
    if signal.minimum is None or signal.maximum is None:
        return field_raw_range(signal)
    return (round((signal.minimum - signal.offset) / signal.scale),
            round((signal.maximum - signal.offset) / signal.scale))


def is_scaled(signal):
    """A signal the codec holds as a float: its physical value is not its raw integer."""
    return not signal.is_float and (signal.scale != 1 or signal.offset != 0)


def physical_range(signal):
    low, high = raw_range(signal)
    return low * signal.scale + signal.offset, high * signal.scale + signal.offset


def signal_values(signal, phase):
    """Values over the signal's whole range; `phase` moves the off-grid offsets so two calls differ."""
    if signal.is_float:
        shift = phase % len(FLOAT32_VALUES)
        return [float32(value) for value in FLOAT32_VALUES[shift:] + FLOAT32_VALUES[:shift]]
    low, high = raw_range(signal)
    if high - low + 1 <= EVERY_RAW_VALUE_UP_TO:
        raws = list(range(low, high + 1))
    else:
        raws = sorted({low, low + 1, high - 1, high} |
                      {low + round(i * (high - low) / (SPREAD_COUNT - 1)) for i in range(SPREAD_COUNT)})
    if not is_scaled(signal):
        return raws
    minimum, maximum = physical_range(signal)
    values = []
    for index, raw in enumerate(raws):
        # Golden-ratio offsets in [-0.4, 0.4] steps; none at the range's ends, which must be hit exactly.
        offset_steps = 0.0 if raw in (low, high) else (((index + phase) * 0.6180339887) % 1.0 - 0.5) * 0.8
        values.append(float32_within(raw * signal.scale + signal.offset + offset_steps * signal.scale,
                                     minimum, maximum))
    return values


def value_sets(message, phase=0):
    """Signal dicts for one message, as many as its longest value list; each signal cycles through its values,
    shifted per signal so equal ranges do not move in lockstep."""
    columns = [signal_values(signal, phase) for signal in message.signals]
    count = max((len(column) for column in columns), default=1)
    return [{signal.name: column[(k + 37 * i) % len(column)]
             for i, (signal, column) in enumerate(zip(message.signals, columns))}
            for k in range(count)]


def step(signal):
    """One quantisation step of a scaled signal."""
    return signal.scale


QUANTISATION_SLACK = 1e-9


def agrees(signal, ours, theirs):
    """Within one quantisation step for a scaled signal; exactly equal for integers and floats."""
    if is_scaled(signal):
        return abs(ours - theirs) <= step(signal) + QUANTISATION_SLACK
    return ours == theirs
