"""docs/can/leash.dbc against the C++ codec (hal/can/codec), with cantools: the codec's layouts are the DBC's, C++
frames decode in cantools and cantools frames decode in C++ over every signal's whole range, agreeing within one
quantisation step (and byte for byte), and both refuse the same out-of-range values. Run by ctest (label unit) with
the venv Python of scripts/setup.sh; LEASH_CAN_TOOL and LEASH_CAN_DBC name the tool and the DBC."""

import unittest

import can_crosscheck_support as support
import cantools

TOOL = support.environment("LEASH_CAN_TOOL")
DBC = support.environment("LEASH_CAN_DBC")


class DbcCrossCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.db = cantools.database.load_file(DBC)
        cls.layouts = {layout["frame_id"]: layout for layout in support.run_tool(TOOL, "layout")[0]}

    def assert_no_failures(self, failures, what):
        self.assertEqual([], failures[:12], f"{len(failures)} {what}")

    def test_every_dbc_message_has_a_codec_and_every_codec_message_is_in_the_dbc(self):
        self.assertEqual(sorted(message.frame_id for message in self.db.messages), sorted(self.layouts))

    def test_names_lengths_and_cycle_times_agree(self):
        for message in self.db.messages:
            layout = self.layouts[message.frame_id]
            with self.subTest(message=message.name):
                self.assertEqual(message.name, layout["name"])
                self.assertEqual(message.length, layout["dlc"])
                self.assertFalse(message.is_extended_frame)
                self.assertEqual(message.cycle_time or 0, layout["cycle_time_ms"])

    def test_signal_layouts_agree(self):
        for message in self.db.messages:
            layout = {signal["name"]: signal for signal in self.layouts[message.frame_id]["signals"]}
            self.assertEqual(sorted(signal.name for signal in message.signals), sorted(layout), message.name)
            for signal in message.signals:
                ours = layout[signal.name]
                with self.subTest(message=message.name, signal=signal.name):
                    self.assertEqual("little_endian", signal.byte_order)
                    self.assertEqual(signal.start, ours["start_bit"])
                    self.assertEqual(signal.length, ours["length_bits"])
                    expected_type = "float32" if signal.is_float else ("signed" if signal.is_signed else "unsigned")
                    self.assertEqual(expected_type, ours["type"])
                    if signal.is_float:
                        continue
                    self.assertEqual(signal.scale, ours["factor"])
                    self.assertEqual(signal.offset, ours["offset"])
                    self.assertEqual(support.raw_range(signal), (ours["raw_minimum"], ours["raw_maximum"]))
                    if signal.minimum is not None:
                        self.assertAlmostEqual(signal.minimum, ours["raw_minimum"] * ours["factor"] + ours["offset"],
                                               delta=support.QUANTISATION_SLACK)
                        self.assertAlmostEqual(signal.maximum, ours["raw_maximum"] * ours["factor"] + ours["offset"],
                                               delta=support.QUANTISATION_SLACK)

    def test_cpp_frames_decode_in_cantools_over_every_signal_range(self):
        requests = [{"frame_id": message.frame_id, "signals": values}
                    for message in self.db.messages for values in support.value_sets(message, phase=0)]
        results = support.run_tool(TOOL, "encode", requests)
        self.assertEqual(len(requests), len(results))
        failures = []
        worst_steps = 0.0
        for request, result in zip(requests, results):
            message = self.db.get_message_by_frame_id(request["frame_id"])
            if result["error"] != "none" or result["dlc"] != message.length:
                failures.append(f"{message.name} {request['signals']}: {result}")
                continue
            data = bytes(result["data"])
            expected = message.encode(request["signals"], strict=True)
            if data != expected:
                failures.append(f"{message.name} {request['signals']}: C++ {data.hex()} cantools {expected.hex()}")
            decoded = message.decode(data, decode_choices=False)
            for signal in message.signals:
                sent = request["signals"][signal.name]
                if not support.agrees(signal, decoded[signal.name], sent):
                    failures.append(f"{message.name}.{signal.name}: sent {sent}, cantools read {decoded[signal.name]}")
                if support.is_scaled(signal):
                    worst_steps = max(worst_steps, abs(decoded[signal.name] - sent) / support.step(signal))
        self.assert_no_failures(failures, "C++ frames cantools disagrees with")
        print(f"\n{len(requests)} C++ frames decoded by cantools; worst difference {worst_steps:.3f} steps")

    def test_cantools_frames_decode_in_cpp_over_every_signal_range(self):
        frames = []
        for message in self.db.messages:
            for values in support.value_sets(message, phase=7):
                data = message.encode(values, strict=True)
                frames.append({"frame_id": message.frame_id, "dlc": len(data), "data": list(data)})
        results = support.run_tool(TOOL, "decode", frames)
        self.assertEqual(len(frames), len(results))
        failures = []
        for frame, result in zip(frames, results):
            message = self.db.get_message_by_frame_id(frame["frame_id"])
            if result["error"] != "none":
                failures.append(f"{message.name} {bytes(frame['data']).hex()}: {result['error']}")
                continue
            expected = message.decode(bytes(frame["data"]), decode_choices=False)
            for signal in message.signals:
                ours = result["signals"][signal.name]
                if not support.agrees(signal, ours, expected[signal.name]):
                    failures.append(f"{message.name}.{signal.name}: cantools {expected[signal.name]}, C++ {ours}")
        self.assert_no_failures(failures, "cantools frames C++ disagrees with")
        print(f"\n{len(frames)} cantools frames decoded by C++")

    def test_raw_values_beyond_the_dbc_range_are_out_of_range_in_cpp(self):
        frames, cases = [], []
        for message in self.db.messages:
            baseline = support.value_sets(message)[0]
            raw_baseline = {signal.name: (baseline[signal.name] if signal.is_float
                                          else round((baseline[signal.name] - signal.offset) / signal.scale))
                            for signal in message.signals}
            for signal in message.signals:
                if signal.is_float:
                    continue
                low, high = support.raw_range(signal)
                field_low, field_high = support.field_raw_range(signal)
                for beyond in (low - 1, high + 1):
                    if field_low <= beyond <= field_high:
                        data = message.encode({**raw_baseline, signal.name: beyond}, scaling=False, strict=False)
                        frames.append({"frame_id": message.frame_id, "dlc": len(data), "data": list(data)})
                        cases.append(f"{message.name}.{signal.name} raw {beyond}")
        self.assertGreater(len(cases), 20)
        results = support.run_tool(TOOL, "decode", frames)
        failures = [f"{case}: {result['error']}" for case, result in zip(cases, results)
                    if result["error"] != "out_of_range"]
        self.assert_no_failures(failures, "out-of-range raw values C++ accepted")

    def test_values_beyond_the_dbc_range_are_refused_by_cpp_and_by_cantools(self):
        requests, cases = [], []
        for message in self.db.messages:
            baseline = support.value_sets(message)[0]
            for signal in message.signals:
                if signal.is_float or signal.minimum is None:
                    continue
                low, high = support.raw_range(signal)
                field_low, field_high = support.field_raw_range(signal)
                for beyond in (low - 1, high + 1):
                    # An integer field cannot even hold a value beyond its bits; a scaled one is a float in C++.
                    if not support.is_scaled(signal) and not field_low <= beyond <= field_high:
                        continue
                    value = beyond * signal.scale + signal.offset
                    values = {**baseline, signal.name: value}
                    with self.assertRaises(cantools.database.EncodeError, msg=f"{message.name}.{signal.name}"):
                        message.encode(values, strict=True)
                    requests.append({"frame_id": message.frame_id, "signals": values})
                    cases.append(f"{message.name}.{signal.name} = {value}")
        self.assertGreater(len(cases), 20)
        results = support.run_tool(TOOL, "encode", requests)
        failures = [f"{case}: {result['error']}" for case, result in zip(cases, results)
                    if result["error"] != "out_of_range"]
        self.assert_no_failures(failures, "out-of-range values C++ encoded")


if __name__ == "__main__":
    unittest.main()
