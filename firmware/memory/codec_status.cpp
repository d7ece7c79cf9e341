#include "firmware/memory/codec_status.hpp"

namespace leash {

const char* to_string(DecodeStatus status) {
  switch (status) {
    case DecodeStatus::ok: return "ok";
    case DecodeStatus::too_short: return "too short to be a network file";
    case DecodeStatus::bad_magic: return "not a leash network file (bad magic)";
    case DecodeStatus::unsupported_version: return "unsupported format version";
    case DecodeStatus::size_mismatch: return "size differs from the header's (truncated or trailing bytes)";
    case DecodeStatus::bad_crc: return "CRC mismatch (corrupted file)";
    case DecodeStatus::capacity_mismatch: return "written by a build with other capacities";
    case DecodeStatus::count_exceeds_capacity: return "a count exceeds this build's capacity";
    case DecodeStatus::invalid_content: return "invalid content (an index or a value out of range)";
  }
  return "unknown decode status";
}

const char* to_string(EncodeStatus status) {
  switch (status) {
    case EncodeStatus::ok: return "ok";
    case EncodeStatus::buffer_too_small: return "output buffer too small";
    case EncodeStatus::invalid_content: return "the network holds a value that could not be loaded back";
  }
  return "unknown encode status";
}

}  // namespace leash
