#!/usr/bin/env python3
"""The CAN bus load of leash's periodic frames, from docs/can/leash.dbc: each message's worst-case frame length
(classic CAN, 11-bit id, worst-case bit stuffing) times its rate (GenMsgCycleTime), against the bus bit rate (the
DBC's Baudrate attribute, or --bitrate). Prints every message's share and the total; event frames are listed but
carry no steady load.

    host/tools/can_bus_load.py docs/can/leash.dbc [--bitrate 1000000] [--goal-percent 30]

Needs cantools (build/venv from scripts/setup.sh) to read the DBC; the frame arithmetic is standard library only.
"""

import argparse
import sys

# Classic base frame: SOF 1, identifier 11, RTR 1, IDE 1, r0 1, DLC 4, data, CRC 15 are stuffed (34 + 8n bits);
# CRC delimiter 1, ACK 2, EOF 7 and the 3-bit interframe space (13 bits) are not.
STUFFED_OVERHEAD_BITS = 34
UNSTUFFED_TAIL_BITS = 13


def frame_bits(data_bytes: int, worst_case_stuffing: bool = True) -> int:
    """Bits one frame occupies on the bus. Worst case: a stuff bit after every 4 bits of the stuffed part after the
    first, as in Davis et al., "Controller Area Network (CAN) schedulability analysis: refuted, revisited and
    revised" (2007)."""
    if not 0 <= data_bytes <= 8:
        raise ValueError(f"a classic CAN frame has 0 to 8 data bytes, not {data_bytes}")
    stuffed = STUFFED_OVERHEAD_BITS + 8 * data_bytes
    stuff_bits = (stuffed - 1) // 4 if worst_case_stuffing else 0
    return stuffed + UNSTUFFED_TAIL_BITS + stuff_bits


def load_rows(messages, bitrate_bps: float):
    """(name, frame id, dlc, bits, period ms or None, bit/s, percent of the bus) per message, periodic ones first."""
    rows = []
    for name, frame_id, dlc, period_ms in messages:
        bits = frame_bits(dlc)
        bits_per_s = bits * 1000.0 / period_ms if period_ms else 0.0
        rows.append((name, frame_id, dlc, bits, period_ms, bits_per_s, 100.0 * bits_per_s / bitrate_bps))
    return sorted(rows, key=lambda row: (row[4] is None, row[1]))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dbc")
    parser.add_argument("--bitrate", type=float, help="bit/s; default: the DBC's Baudrate attribute")
    parser.add_argument("--goal-percent", type=float, default=30.0)
    options = parser.parse_args(argv)

    try:
        import cantools  # pylint: disable=import-outside-toplevel
    except ImportError:
        sys.exit(f"can_bus_load: cantools is not installed for {sys.executable}: scripts/setup.sh makes build/venv")
    db = cantools.database.load_file(options.dbc)
    bitrate_bps = options.bitrate or next((bus.baudrate for bus in db.buses if bus.baudrate), None)
    if not bitrate_bps:
        sys.exit("can_bus_load: the DBC names no Baudrate; pass --bitrate")
    if any(message.is_extended_frame or message.is_fd for message in db.messages):
        sys.exit("can_bus_load: only classic frames with 11-bit ids are modelled")

    rows = load_rows([(m.name, m.frame_id, m.length, m.cycle_time) for m in db.messages], bitrate_bps)
    print(f"bus load at {bitrate_bps / 1e6:g} Mbit/s, worst-case bit stuffing, classic CAN 11-bit ids ({options.dbc})")
    print(f"{'message':32} {'id':>6} {'dlc':>3} {'bits':>4} {'period':>9} {'bit/s':>9} {'load':>8}")
    for name, frame_id, dlc, bits, period_ms, bits_per_s, percent in rows:
        period = f"{period_ms} ms" if period_ms else "event"
        print(f"{name:32} {frame_id:#6x} {dlc:3} {bits:4} {period:>9} {bits_per_s:9.0f} {percent:7.3f}%")
    total_bps = sum(row[5] for row in rows)
    total_percent = 100.0 * total_bps / bitrate_bps
    nominal_bps = sum(frame_bits(row[2], worst_case_stuffing=False) * 1000.0 / row[4] for row in rows if row[4])
    print(f"total periodic load {total_bps:.0f} bit/s = {total_percent:.2f}% of the bus "
          f"(goal under {options.goal_percent:g}%: {'met' if total_percent < options.goal_percent else 'NOT met'}); "
          f"without stuffing {100.0 * nominal_bps / bitrate_bps:.2f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main())
