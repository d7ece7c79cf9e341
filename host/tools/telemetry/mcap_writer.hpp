#pragma once
// A writer of MCAP files (https://mcap.dev/spec, format version 0), the container ROS 2 bags, Foxglove and
// PlotJuggler open. It writes what a reader needs to seek: messages in chunks, each followed by one message index
// per channel, then a summary section with the schemas, the channels, the statistics and a chunk index per chunk,
// its summary offsets, and the footer. Chunks are uncompressed; every CRC the format has is filled in (data
// section, chunks, summary). A recorder killed before finish() leaves the chunks written so far, which a reader
// reads by streaming the file from the start.
//
// The file is written as it grows, through a stdio stream: a chunk reaches the disk when it is closed (at
// chunk_size_bytes, or by close_chunk()).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace leash::telemetry {

struct McapWriterParameters {
  /// A chunk is closed once its records reach this size: 1 MiB, rosbag2's default, about 2 s of a SIL run's
  /// telemetry at full speed and a minute of the robot's.
  std::size_t chunk_size_bytes = 1U << 20U;
};

class McapWriter {
 public:
  /// Creates (or truncates) `path` and writes the magic and the header record. Throws std::runtime_error naming the
  /// path when the file cannot be opened.
  McapWriter(const std::string& path, std::string_view profile, std::string_view library,
             const McapWriterParameters& parameters = {});
  /// Finishes the file if finish() was not called; a write error then is lost (call finish() to see it).
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// A schema record (written at once, outside the chunks, and again in the summary); returns its id (1, 2, ...).
  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data);
  /// A channel record on `schema_id` (as add_schema); returns its id (0, 1, ...).
  std::uint16_t add_channel(std::uint16_t schema_id, std::string_view topic, std::string_view message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  /// One message of `channel_id`; `sequence` is the publisher's count, 0 when it has none.
  void write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                     std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size);
  /// Writes the open chunk, if it holds a message, with its message indexes, and flushes the file.
  void close_chunk();
  /// Closes the chunk, writes the summary, the footer and the closing magic, and closes the file. Throws
  /// std::runtime_error naming the path if any write failed. Later calls do nothing.
  void finish();

  std::uint64_t message_count() const { return message_count_; }

 private:
  struct MessageIndexEntry {
    std::uint64_t log_time_ns;
    std::uint64_t offset;  ///< in the chunk's uncompressed records
  };
  struct Chunk {
    std::vector<std::uint8_t> records;
    std::map<std::uint16_t, std::vector<MessageIndexEntry>> index;
    std::uint64_t start_ns = 0;
    std::uint64_t end_ns = 0;
    bool empty() const { return index.empty(); }
  };

  /// Writes `bytes` to the file, counting them into the data section's CRC while in the data section.
  void write_out(const std::vector<std::uint8_t>& bytes);
  void write_summary_and_footer();

  std::string path_;
  McapWriterParameters parameters_;
  std::FILE* file_ = nullptr;
  bool failed_ = false;
  bool in_data_section_ = true;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  Chunk chunk_;
  std::vector<std::vector<std::uint8_t>> schema_records_;
  std::vector<std::vector<std::uint8_t>> channel_records_;
  std::vector<std::vector<std::uint8_t>> chunk_index_records_;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts_;
  std::uint64_t message_count_ = 0;
  std::uint64_t first_message_ns_ = 0;
  std::uint64_t last_message_ns_ = 0;
};

}  // namespace leash::telemetry
