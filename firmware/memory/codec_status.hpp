#pragma once
// What encode() and decode() report (network_codec.hpp). Every way a file can be wrong has its own status, so the
// runtime's log says whether the memory was cut short, corrupted, or written by another build.

#include <cstddef>
#include <cstdint>

namespace leash {

enum class DecodeStatus : std::uint8_t {
  ok,
  too_short,               ///< shorter than a header and a CRC
  bad_magic,               ///< not a leash network file
  unsupported_version,     ///< written by a newer (or unknown) format version
  size_mismatch,           ///< the header's size differs from the bytes given (truncated, or trailing bytes), or
                           ///< the payload does not end where the header says
  bad_crc,                 ///< the bytes were corrupted
  capacity_mismatch,       ///< an intact file written by a build with other capacities
  count_exceeds_capacity,  ///< a count in use (prototypes, place cells, contexts, a cell's landmarks) over capacity
  invalid_content,         ///< a value the network cannot hold: a prototype index out of range, an azimuth
                           ///< neuron >= 72, a non-finite weight or orientation, a prototype value outside [0, 1]
};

/// A short human-readable reason, for logs and error messages.
const char* to_string(DecodeStatus status);

enum class EncodeStatus : std::uint8_t {
  ok,
  buffer_too_small,  ///< nothing written: the output span is smaller than encoded_size()
  invalid_content,   ///< the network holds a value decode() would reject (a NaN orientation, say): saving it
                     ///< would replace a loadable memory with an unloadable one
};

const char* to_string(EncodeStatus status);

struct EncodeResult {
  EncodeStatus status = EncodeStatus::ok;
  /// Bytes written when ok; bytes needed when buffer_too_small.
  std::size_t size_bytes = 0;

  bool ok() const { return status == EncodeStatus::ok; }
};

}  // namespace leash
