#include "host/tools/telemetry/mcap_writer.hpp"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace leash::telemetry {

namespace {

// Record opcodes (MCAP spec, "Records").
enum class Opcode : std::uint8_t {
  header = 0x01,
  footer = 0x02,
  schema = 0x03,
  channel = 0x04,
  message = 0x05,
  chunk = 0x06,
  message_index = 0x07,
  chunk_index = 0x08,
  statistics = 0x0B,
  summary_offset = 0x0E,
  data_end = 0x0F,
};

constexpr std::uint8_t kMagic[] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

std::uint32_t crc32_of(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0) {
  // zlib's crc32 takes a uInt length: feed it in pieces that fit.
  while (size > 0) {
    const auto piece = static_cast<uInt>(std::min<std::size_t>(size, 1U << 30U));
    crc = static_cast<std::uint32_t>(::crc32(crc, data, piece));
    data += piece;
    size -= piece;
  }
  return crc;
}
std::uint32_t crc32_of(const std::vector<std::uint8_t>& bytes, std::uint32_t crc = 0) {
  return crc32_of(bytes.data(), bytes.size(), crc);
}

/// Little-endian fields of a record's content, in the spec's primitive encodings.
class Fields {
 public:
  Fields& u8(std::uint8_t value) { return little_endian(value, 1); }
  Fields& u16(std::uint16_t value) { return little_endian(value, 2); }
  Fields& u32(std::uint32_t value) { return little_endian(value, 4); }
  Fields& u64(std::uint64_t value) { return little_endian(value, 8); }
  /// String and Bytes with a uint32 length prefix.
  Fields& text(std::string_view value) {
    u32(static_cast<std::uint32_t>(value.size()));
    bytes_.insert(bytes_.end(), value.begin(), value.end());
    return *this;
  }
  Fields& raw(const std::uint8_t* data, std::size_t size) {
    bytes_.insert(bytes_.end(), data, data + size);
    return *this;
  }
  Fields& raw(const std::vector<std::uint8_t>& data) { return raw(data.data(), data.size()); }
  /// A Map or Array: its entries' byte length (uint32) and then the entries.
  Fields& prefixed_u32(const Fields& entries) {
    u32(static_cast<std::uint32_t>(entries.bytes_.size()));
    return raw(entries.bytes_);
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  Fields& little_endian(std::uint64_t value, int size) {
    for (int i = 0; i < size; ++i) bytes_.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
    return *this;
  }
  std::vector<std::uint8_t> bytes_;
};

/// A whole record: opcode, content length (uint64), content.
std::vector<std::uint8_t> record(Opcode opcode, const Fields& content) {
  Fields framed;
  framed.u8(static_cast<std::uint8_t>(opcode)).u64(content.bytes().size()).raw(content.bytes());
  return framed.bytes();
}

void append(std::vector<std::uint8_t>& to, const std::vector<std::uint8_t>& bytes) {
  to.insert(to.end(), bytes.begin(), bytes.end());
}

}  // namespace

McapWriter::McapWriter(const std::string& path, std::string_view profile, std::string_view library,
                       const McapWriterParameters& parameters)
    : path_(path), parameters_(parameters), file_(std::fopen(path.c_str(), "wb")) {
  if (file_ == nullptr) throw std::runtime_error("cannot open " + path + " for writing: " + std::strerror(errno));
  write_out(std::vector<std::uint8_t>(std::begin(kMagic), std::end(kMagic)));
  write_out(record(Opcode::header, Fields().text(profile).text(library)));
}

McapWriter::~McapWriter() {
  try {
    finish();
  } catch (const std::exception&) {
    // A destructor may not throw; finish() is where a caller sees the error.
  }
}

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding, std::string_view data) {
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);  // 0 means "no schema"
  schema_records_.push_back(record(Opcode::schema, Fields().u16(id).text(name).text(encoding).text(data)));
  write_out(schema_records_.back());
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, std::string_view topic,
                                      std::string_view message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  const auto id = static_cast<std::uint16_t>(channel_records_.size());
  Fields entries;
  for (const auto& [key, value] : metadata) entries.text(key).text(value);
  Fields channel;
  channel.u16(id).u16(schema_id).text(topic).text(message_encoding).prefixed_u32(entries);
  channel_records_.push_back(record(Opcode::channel, channel));
  write_out(channel_records_.back());
  channel_message_counts_[id] = 0;
  return id;
}

void McapWriter::write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                               std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size) {
  if (file_ == nullptr) return;
  if (chunk_.empty()) chunk_.start_ns = chunk_.end_ns = log_time_ns;
  chunk_.start_ns = std::min(chunk_.start_ns, log_time_ns);
  chunk_.end_ns = std::max(chunk_.end_ns, log_time_ns);
  chunk_.index[channel_id].push_back({log_time_ns, chunk_.records.size()});
  Fields message;
  message.u16(channel_id).u32(sequence).u64(log_time_ns).u64(publish_time_ns).raw(data, size);
  append(chunk_.records, record(Opcode::message, message));
  first_message_ns_ = message_count_ == 0 ? log_time_ns : std::min(first_message_ns_, log_time_ns);
  last_message_ns_ = message_count_ == 0 ? log_time_ns : std::max(last_message_ns_, log_time_ns);
  ++message_count_;
  ++channel_message_counts_[channel_id];
  if (chunk_.records.size() >= parameters_.chunk_size_bytes) close_chunk();
}

void McapWriter::close_chunk() {
  if (file_ == nullptr || chunk_.empty()) return;
  const std::uint64_t chunk_start = offset_;
  const std::vector<std::uint8_t> chunk_record =
      record(Opcode::chunk, Fields()
                                .u64(chunk_.start_ns)
                                .u64(chunk_.end_ns)
                                .u64(chunk_.records.size())
                                .u32(crc32_of(chunk_.records))
                                .text("")  // no compression
                                .u64(chunk_.records.size())
                                .raw(chunk_.records));
  write_out(chunk_record);
  // One message index per channel, right after the chunk; the chunk index says where each one starts.
  const std::uint64_t indexes_start = offset_;
  Fields index_offsets;
  for (const auto& [channel_id, entries] : chunk_.index) {
    index_offsets.u16(channel_id).u64(offset_);
    Fields pairs;
    for (const MessageIndexEntry& entry : entries) pairs.u64(entry.log_time_ns).u64(entry.offset);
    write_out(record(Opcode::message_index, Fields().u16(channel_id).prefixed_u32(pairs)));
  }
  chunk_index_records_.push_back(record(Opcode::chunk_index, Fields()
                                                                 .u64(chunk_.start_ns)
                                                                 .u64(chunk_.end_ns)
                                                                 .u64(chunk_start)
                                                                 .u64(chunk_record.size())
                                                                 .prefixed_u32(index_offsets)
                                                                 .u64(offset_ - indexes_start)
                                                                 .text("")
                                                                 .u64(chunk_.records.size())
                                                                 .u64(chunk_.records.size())));
  chunk_ = Chunk{};
  if (std::fflush(file_) != 0) failed_ = true;
}

void McapWriter::finish() {
  if (file_ == nullptr) return;
  close_chunk();
  write_out(record(Opcode::data_end, Fields().u32(data_crc_)));
  in_data_section_ = false;
  write_summary_and_footer();
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed_ || !closed) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
}

void McapWriter::write_summary_and_footer() {
  const std::uint64_t summary_start = offset_;
  std::vector<std::uint8_t> summary;
  Fields offsets;  // the summary offset records, one per group
  const auto group = [&](Opcode opcode, const std::vector<std::vector<std::uint8_t>>& records) {
    const std::uint64_t group_start = summary_start + summary.size();
    for (const auto& bytes : records) append(summary, bytes);
    const std::uint64_t group_length = summary_start + summary.size() - group_start;
    offsets.raw(record(Opcode::summary_offset,
                       Fields().u8(static_cast<std::uint8_t>(opcode)).u64(group_start).u64(group_length)));
  };
  Fields counts;
  for (const auto& [channel_id, count] : channel_message_counts_) counts.u16(channel_id).u64(count);
  Fields statistics;
  statistics.u64(message_count_)
      .u16(static_cast<std::uint16_t>(schema_records_.size()))
      .u32(static_cast<std::uint32_t>(channel_records_.size()))
      .u32(0)  // attachments
      .u32(0)  // metadata
      .u32(static_cast<std::uint32_t>(chunk_index_records_.size()))
      .u64(first_message_ns_)
      .u64(last_message_ns_)
      .prefixed_u32(counts);
  group(Opcode::schema, schema_records_);
  group(Opcode::channel, channel_records_);
  group(Opcode::statistics, {record(Opcode::statistics, statistics)});
  group(Opcode::chunk_index, chunk_index_records_);
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  append(summary, offsets.bytes());
  // The summary CRC covers the summary section and the footer up to its own crc field.
  Fields footer_head;
  footer_head.u8(static_cast<std::uint8_t>(Opcode::footer)).u64(8 + 8 + 4).u64(summary_start).u64(summary_offset_start);
  const std::uint32_t summary_crc = crc32_of(footer_head.bytes(), crc32_of(summary));
  write_out(summary);
  write_out(footer_head.bytes());
  write_out(Fields().u32(summary_crc).bytes());
  write_out(std::vector<std::uint8_t>(std::begin(kMagic), std::end(kMagic)));
}

void McapWriter::write_out(const std::vector<std::uint8_t>& bytes) {
  if (file_ == nullptr) {
    failed_ = true;
    return;
  }
  if (in_data_section_) data_crc_ = crc32_of(bytes, data_crc_);
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) failed_ = true;
  offset_ += bytes.size();
}

}  // namespace leash::telemetry
