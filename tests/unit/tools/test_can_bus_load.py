"""host/tools/can_bus_load.py: frame lengths with worst-case stuffing, and each message's share of the bus."""

import importlib.util
import os
import unittest
from pathlib import Path

TOOL = Path(os.environ.get("LEASH_CAN_BUS_LOAD", Path(__file__).resolve().parents[3] / "host/tools/can_bus_load.py"))
_spec = importlib.util.spec_from_file_location("can_bus_load", TOOL)
can_bus_load = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(can_bus_load)


class FrameBitsTest(unittest.TestCase):
    def test_eight_byte_frame_is_111_bits_and_135_with_worst_case_stuffing(self):
        self.assertEqual(111, can_bus_load.frame_bits(8, worst_case_stuffing=False))
        self.assertEqual(135, can_bus_load.frame_bits(8))

    def test_empty_frame_is_47_bits_and_55_with_worst_case_stuffing(self):
        self.assertEqual(47, can_bus_load.frame_bits(0, worst_case_stuffing=False))
        self.assertEqual(55, can_bus_load.frame_bits(0))

    def test_one_stuff_bit_per_four_stuffed_bits_after_the_first(self):
        # 42 stuffed bits (34 + 8) can hold (42 - 1) // 4 = 10 stuff bits.
        self.assertEqual(42 + 13 + 10, can_bus_load.frame_bits(1))
        self.assertEqual(74 + 13 + 18, can_bus_load.frame_bits(5))

    def test_more_than_eight_bytes_is_no_classic_frame(self):
        with self.assertRaises(ValueError):
            can_bus_load.frame_bits(9)
        with self.assertRaises(ValueError):
            can_bus_load.frame_bits(-1)


class LoadRowsTest(unittest.TestCase):
    def test_share_is_bits_times_rate_over_the_bit_rate(self):
        rows = can_bus_load.load_rows([("Fast", 0x09, 8, 10), ("Empty", 0x02, 0, 100)], 1_000_000)
        by_name = {row[0]: row for row in rows}
        self.assertEqual((135, 10, 13500.0), by_name["Fast"][3:6])
        self.assertAlmostEqual(1.35, by_name["Fast"][6])
        self.assertEqual((55, 100, 550.0), by_name["Empty"][3:6])
        self.assertAlmostEqual(0.055, by_name["Empty"][6])

    def test_event_frames_carry_no_steady_load_and_come_last(self):
        rows = can_bus_load.load_rows([("Event", 0x07, 8, None), ("Cyclic", 0x21, 8, 100)], 500_000)
        self.assertEqual(["Cyclic", "Event"], [row[0] for row in rows])
        self.assertEqual(0.0, rows[1][5])
        self.assertAlmostEqual(100.0 * 1350 / 500_000, rows[0][6])


if __name__ == "__main__":
    unittest.main()
