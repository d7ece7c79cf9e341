#pragma once
// An older version of a network file, for the tests that check the codec still reads it and the fuzz corpus.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "firmware/memory/little_endian.hpp"
#include "firmware/memory/network_header.hpp"

namespace leash::test {

/// The file of an older `version` (1 or 2) for the network the current file `bytes` holds: the same bytes without
/// each couple's gripper-context inhibitions (versions 1 and 2) and home context (version 1).
inline std::vector<std::uint8_t> older_network_file(const std::vector<std::uint8_t>& bytes, std::uint32_t version) {
  using namespace network_format;
  const std::span<const std::uint8_t> view(bytes);
  const std::uint32_t prototypes = load_le<std::uint32_t>(view, kPrototypeCountOffset);
  const std::uint32_t cells = load_le<std::uint32_t>(view, kPlaceCellCountOffset);
  std::vector<std::uint8_t> older(bytes.begin(), bytes.begin() + kHeaderBytes + prototypes * kPrototypeBytes);
  std::size_t offset = older.size();
  for (std::uint32_t i = 0; i < cells; ++i) {
    const std::size_t landmarks = load_le<std::uint16_t>(view, offset);
    const std::size_t kept_bytes = kLandmarkCountBytes + landmarks * kStoredLandmarkBytes + kFloatBytes +
                                   (version >= kHomeContextVersion ? kHomeContextBytes : 0U);
    older.insert(older.end(), bytes.begin() + static_cast<std::ptrdiff_t>(offset),
                 bytes.begin() + static_cast<std::ptrdiff_t>(offset + kept_bytes));
    offset += kLandmarkCountBytes + landmarks * kStoredLandmarkBytes + kFloatBytes + kHomeContextBytes +
              kGripperInhibitionBytes;
  }
  older.insert(older.end(), bytes.begin() + static_cast<std::ptrdiff_t>(offset), bytes.end());
  const std::span<std::uint8_t> out(older);
  store_le(out, kVersionOffset, version);
  store_le(out, kSizeOffset, static_cast<std::uint32_t>(older.size()));
  seal_crc(out);
  return older;
}

}  // namespace leash::test
