"""The ODrive messages of docs/can/leash.dbc against ODrive's own DBC (../shared/reference/odrive-cansimple.dbc,
which describes node 0; node N's frame id is N << 5 | cmd_id): the same layouts, and what the C++ codec sends and
parses decodes identically in both. The reference lives outside the repository, so without it this check exits 77,
which ctest reports as skipped. LEASH_CAN_TOOL, LEASH_CAN_DBC and LEASH_ODRIVE_DBC name the tool and the two DBCs."""

import os
import sys
import unittest

import can_crosscheck_support as support
import cantools

TOOL = support.environment("LEASH_CAN_TOOL")
DBC = support.environment("LEASH_CAN_DBC")
REFERENCE = support.environment("LEASH_ODRIVE_DBC")
# Real CAN Simple messages of firmware 0.5 that the reference DBC leaves out (they carry no signals).
NOT_IN_REFERENCE = {0x02: "Estop", 0x18: "Clear_Errors"}
AXIS_PREFIXES = ("LeftAxis_", "RightAxis_")


class OdriveReferenceCrossCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.db = cantools.database.load_file(DBC)
        cls.reference = cantools.database.load_file(REFERENCE)
        cls.odrive_messages = [message for message in cls.db.messages if message.name.startswith(AXIS_PREFIXES)]
        cls.pairs = []
        for message in cls.odrive_messages:
            command = message.frame_id & 0x1F
            if command not in NOT_IN_REFERENCE:
                cls.pairs.append((message, cls.reference.get_message_by_frame_id(command)))

    def test_every_axis_message_is_in_the_reference_but_the_two_it_lacks(self):
        commands = {message.frame_id & 0x1F for message in self.odrive_messages}
        reference_commands = {message.frame_id for message in self.reference.messages}
        self.assertEqual(set(NOT_IN_REFERENCE), commands - reference_commands)
        self.assertEqual(2 * len(commands), len(self.odrive_messages))  # both axes
        print(f"\nnot in the reference DBC, checked by the C++ unit tests only: {sorted(NOT_IN_REFERENCE.values())}")

    def test_layouts_are_the_reference_layouts(self):
        for ours, theirs in self.pairs:
            with self.subTest(message=ours.name):
                self.assertEqual(theirs.name, ours.name.split("_", 1)[1])
                self.assertEqual(theirs.length, ours.length)
                self.assertEqual(sorted(s.name for s in theirs.signals), sorted(s.name for s in ours.signals))
                for signal in ours.signals:
                    reference = theirs.get_signal_by_name(signal.name)
                    for attribute in ("start", "length", "byte_order", "is_signed", "is_float", "scale", "offset"):
                        self.assertEqual(getattr(reference, attribute), getattr(signal, attribute),
                                         f"{signal.name}.{attribute}")

    def test_cpp_frames_decode_identically_with_the_reference(self):
        requests = [{"frame_id": ours.frame_id, "signals": values}
                    for ours, _ in self.pairs for values in support.value_sets(ours)]
        results = support.run_tool(TOOL, "encode", requests)
        references = dict((ours.frame_id, theirs) for ours, theirs in self.pairs)
        failures = []
        for request, result in zip(requests, results):
            ours = self.db.get_message_by_frame_id(request["frame_id"])
            data = bytes(result["data"])
            by_reference = references[request["frame_id"]].decode(data, decode_choices=False)
            by_ours = ours.decode(data, decode_choices=False)
            if result["error"] != "none" or by_reference != by_ours or by_reference != request["signals"]:
                failures.append(f"{ours.name} sent {request['signals']}: reference {by_reference}, ours {by_ours}")
        self.assertEqual([], failures[:12], f"{len(failures)} frames decode differently")
        print(f"\n{len(requests)} C++ axis frames decode identically with ODrive's DBC")

    def test_reference_frames_decode_in_cpp_as_the_reference_reads_them(self):
        frames, expected = [], []
        for ours, theirs in self.pairs:
            node_base = ours.frame_id & ~0x1F
            for values in support.value_sets(ours, phase=3):
                data = theirs.encode(values)
                frames.append({"frame_id": node_base | theirs.frame_id, "dlc": len(data), "data": list(data)})
                expected.append(theirs.decode(data, decode_choices=False))
        results = support.run_tool(TOOL, "decode", frames)
        failures = [f"{frame}: {result}" for frame, result, values in zip(frames, results, expected)
                    if result["error"] != "none" or result["signals"] != values]
        self.assertEqual([], failures[:12], f"{len(failures)} reference frames C++ reads differently")


if __name__ == "__main__":
    if not os.path.isfile(REFERENCE):
        print(f"SKIP: ODrive's DBC is not at {REFERENCE} (it is not beside the repository); "
              "the repository's own cross-check (test_can_dbc_crosscheck) does not need it")
        sys.exit(77)
    unittest.main()
