"""leash's MCAP writer, read back by a reader it did not write: PyPI's mcap and mcap-ros2-support. The file comes
from mcap_writer_sample (two schemas, three channels, 1000 messages over small chunks); every CRC is checked.

    ctest -R test_mcap_writer   (ctest sets MCAP_WRITER_SAMPLE and runs this with the venv's python)
"""

import os
import subprocess
import tempfile
import unittest
from pathlib import Path

from mcap.exceptions import McapError
from mcap.reader import NonSeekingReader, make_reader
from mcap_ros2.decoder import DecoderFactory

SAMPLE = os.environ["MCAP_WRITER_SAMPLE"]
MESSAGES = 1000
FIRST_LOG_TIME_NS = 1_000_000_000
STEP_NS = 1_000_000


def expected_value(index: int):
    """What message `index` holds: channel /b a string of index % 7 'x', the others the index."""
    return "x" * (index % 7) if index % 3 == 1 else index


class McapWriterReadByPyPI(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        cls._temp = tempfile.TemporaryDirectory()
        cls.path = Path(cls._temp.name) / "sample.mcap"
        subprocess.run([SAMPLE, str(cls.path)], check=True, timeout=60)

    @classmethod
    def tearDownClass(cls) -> None:
        cls._temp.cleanup()

    def reader(self, stream):
        return make_reader(stream, validate_crcs=True, decoder_factories=[DecoderFactory()])

    def test_header_schemas_channels_and_statistics(self) -> None:
        with self.path.open("rb") as stream:
            reader = self.reader(stream)
            self.assertEqual((reader.get_header().profile, reader.get_header().library), ("ros2", "mcap_writer_sample"))
            summary = reader.get_summary()
        self.assertEqual({(s.id, s.name, s.encoding, s.data) for s in summary.schemas.values()},
                         {(1, "test_msgs/msg/A", "ros2msg", b"uint32 value\n"),
                          (2, "test_msgs/msg/B", "ros2msg", b"string text\n")})
        self.assertEqual({(c.id, c.schema_id, c.topic, c.message_encoding) for c in summary.channels.values()},
                         {(0, 1, "/a", "cdr"), (1, 2, "/b", "cdr"), (2, 1, "/c", "cdr")})
        self.assertEqual(summary.channels[0].metadata, {"dds_topic": "rt/a"})
        statistics = summary.statistics
        self.assertEqual(statistics.message_count, MESSAGES)
        self.assertEqual(statistics.channel_message_counts, {0: 334, 1: 333, 2: 333})
        self.assertEqual((statistics.schema_count, statistics.channel_count), (2, 3))
        self.assertEqual(statistics.message_start_time, FIRST_LOG_TIME_NS)
        self.assertEqual(statistics.message_end_time, FIRST_LOG_TIME_NS + (MESSAGES - 1) * STEP_NS)
        self.assertGreater(len(summary.chunk_indexes), 5)
        self.assertEqual(statistics.chunk_count, len(summary.chunk_indexes))

    def test_every_message_decodes_to_what_was_written(self) -> None:
        with self.path.open("rb") as stream:
            messages = list(self.reader(stream).iter_decoded_messages(log_time_order=True))
        self.assertEqual(len(messages), MESSAGES)
        for index, (_, channel, message, decoded) in enumerate(messages):
            self.assertEqual(channel.id, index % 3)
            self.assertEqual(message.sequence, index)
            self.assertEqual(message.log_time, FIRST_LOG_TIME_NS + index * STEP_NS)
            self.assertEqual(message.publish_time, message.log_time - 500)
            field = "text" if channel.id == 1 else "value"
            self.assertEqual(getattr(decoded, field), expected_value(index))

    def test_a_time_range_is_found_through_the_index(self) -> None:
        start = FIRST_LOG_TIME_NS + 500 * STEP_NS
        with self.path.open("rb") as stream:
            found = [m.sequence for _, _, m in self.reader(stream).iter_messages(
                topics=["/b"], starting_at=start, ending_before=start + 100 * STEP_NS)]
        self.assertEqual(found, [i for i in range(500, 600) if i % 3 == 1])

    def test_a_file_cut_after_its_chunks_still_gives_every_message_read_from_the_start(self) -> None:
        unfinished = Path(self._temp.name) / "unfinished.mcap"
        subprocess.run([SAMPLE, str(unfinished), "--unfinished"], check=True, timeout=60)
        self.assertLess(unfinished.stat().st_size, self.path.stat().st_size)
        sequences = []
        with unfinished.open("rb") as stream:
            with self.assertRaises(McapError):  # it ends without a summary and a footer
                for _, _, message in NonSeekingReader(stream, validate_crcs=True).iter_messages(log_time_order=False):
                    sequences.append(message.sequence)
        self.assertEqual(sequences, list(range(MESSAGES)))


if __name__ == "__main__":
    unittest.main()
