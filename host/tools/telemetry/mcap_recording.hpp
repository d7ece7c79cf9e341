#pragma once
// A recording of leash's topics as MCAP (docs/telemetry.md, "Recording"): profile "ros2", a channel per topic with
// message encoding "cdr" and its ros2msg schema, each sample's payload the CDR it crossed the wire in (with its
// 4-byte encapsulation header, as rosbag2 stores it). Log time is when the recorder took the sample, publish time
// the writer's source timestamp.

#include <cstddef>
#include <string>
#include <vector>

#include "host/tools/telemetry/mcap_writer.hpp"
#include "host/tools/telemetry/topic_readers.hpp"

namespace leash::telemetry {

class McapRecording {
 public:
  /// Creates `path` with a schema and a channel for each reader's topic. Throws std::runtime_error when the file
  /// cannot be made.
  McapRecording(const std::string& path, const std::vector<TopicReader>& readers);

  /// Takes every sample the readers hold into the file; returns how many.
  std::size_t take_all();
  /// Writes the open chunk to the file, so that what was recorded survives the recorder.
  void flush() { writer_.close_chunk(); }
  /// Writes the index and summary; throws std::runtime_error if a write failed.
  void finish() { writer_.finish(); }

 private:
  struct Channel {
    dds_entity_t reader;
    std::uint16_t id;
  };
  McapWriter writer_;
  std::vector<Channel> channels_;
  std::vector<std::uint8_t> payload_;
};

}  // namespace leash::telemetry
