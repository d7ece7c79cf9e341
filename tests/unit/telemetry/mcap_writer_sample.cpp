// Writes a known MCAP file for test_mcap_writer.py, which reads it back with PyPI's mcap: two schemas, three
// channels, 1000 messages over small chunks, each message's payload and times derived from its index.
//
//   mcap_writer_sample OUT.mcap [--unfinished]    (--unfinished: stop after the chunks, as a killed recorder)

#include <cstdio>
#include <cstring>
#include <exception>
#include <vector>

#include "host/tools/telemetry/mcap_writer.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: mcap_writer_sample OUT.mcap [--unfinished]\n");
    return 2;
  }
  const bool unfinished = argc > 2 && std::strcmp(argv[2], "--unfinished") == 0;
  try {
    leash::telemetry::McapWriter writer(argv[1], "ros2", "mcap_writer_sample", {.chunk_size_bytes = 4096});
    const std::uint16_t first = writer.add_schema("test_msgs/msg/A", "ros2msg", "uint32 value\n");
    const std::uint16_t second = writer.add_schema("test_msgs/msg/B", "ros2msg", "string text\n");
    const std::uint16_t channels[] = {writer.add_channel(first, "/a", "cdr", {{"dds_topic", "rt/a"}}),
                                      writer.add_channel(second, "/b", "cdr"),
                                      writer.add_channel(first, "/c", "cdr")};
    std::vector<std::uint8_t> payload;
    for (std::uint32_t i = 0; i < 1000; ++i) {
      // CDR little endian: the 4-byte encapsulation header, then a uint32 (A) or a string of i % 7 'x' (B).
      payload.assign({0, 1, 0, 0});
      const std::uint32_t channel = i % 3;
      const std::uint32_t value = channel == 1 ? i % 7 + 1 : i;  // B: the string's length with its NUL
      for (int byte = 0; byte < 4; ++byte) payload.push_back(static_cast<std::uint8_t>(value >> (8 * byte)));
      if (channel == 1) {
        payload.insert(payload.end(), i % 7, 'x');
        payload.push_back(0);
      }
      const std::uint64_t log_time_ns = 1'000'000'000ULL + 1'000'000ULL * i;
      writer.write_message(channels[channel], i, log_time_ns, log_time_ns - 500, payload.data(), payload.size());
    }
    if (unfinished) {
      writer.close_chunk();
      std::fflush(nullptr);
      std::_Exit(0);  // no summary, no footer: what a recorder killed after a chunk leaves
    }
    writer.finish();
  } catch (const std::exception& failure) {
    std::fprintf(stderr, "mcap_writer_sample: %s\n", failure.what());
    return 1;
  }
  return 0;
}
