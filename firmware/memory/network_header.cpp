#include "firmware/memory/network_header.hpp"

#include <algorithm>

#include "firmware/memory/crc32.hpp"
#include "firmware/memory/little_endian.hpp"

namespace leash {

namespace {

using namespace network_format;

/// The one table of header fields and their offsets, shared by store_header() and load_header().
template <class Header, class Visit>
void for_each_field(Header& header, Visit visit) {
  visit(kVersionOffset, header.format_version);
  visit(kSizeOffset, header.size_bytes);
  visit(kPlaceCellCapacityOffset, header.capacities.place_cells);
  visit(kPrototypeCapacityOffset, header.capacities.landmark_prototypes);
  visit(kContextCapacityOffset, header.capacities.contexts);
  visit(kLandmarksPerPlaceOffset, header.capacities.landmarks_per_place);
  visit(kLocalViewSizeOffset, header.capacities.local_view_size);
  visit(kContextInputsOffset, header.capacities.context_inputs);
  visit(kPrototypeCountOffset, header.counts.prototypes);
  visit(kPlaceCellCountOffset, header.counts.place_cells);
  visit(kContextCountOffset, header.counts.contexts);
}

NetworkHeader load_header(std::span<const std::uint8_t> bytes) {
  NetworkHeader header;
  for_each_field(header, [bytes](std::size_t offset, std::uint32_t& field) {
    field = load_le<std::uint32_t>(bytes, offset);
  });
  return header;
}

/// The CRC of everything before the CRC slot at the end.
std::uint32_t crc_of_contents(std::span<const std::uint8_t> bytes) {
  return crc32(bytes.first(bytes.size() - kCrcBytes));
}

bool counts_fit(const NetworkCounts& counts, const FormatCapacities& capacities) {
  return counts.prototypes <= capacities.landmark_prototypes && counts.place_cells <= capacities.place_cells &&
         counts.contexts <= capacities.contexts;
}

}  // namespace

void store_header(const NetworkHeader& header, std::span<std::uint8_t> out) {
  std::copy(kMagic.begin(), kMagic.end(), out.begin());
  for_each_field(header, [out](std::size_t offset, const std::uint32_t& field) { store_le(out, offset, field); });
}

DecodeStatus check_header_and_crc(std::span<const std::uint8_t> bytes, const FormatCapacities& build,
                                  NetworkHeader& header) {
  if (bytes.size() < kMinimumBytes) return DecodeStatus::too_short;
  if (!std::equal(kMagic.begin(), kMagic.end(), bytes.begin())) return DecodeStatus::bad_magic;
  const NetworkHeader read = load_header(bytes);
  if (read.format_version < kOldestVersion || read.format_version > kVersion) return DecodeStatus::unsupported_version;
  if (read.size_bytes != bytes.size()) return DecodeStatus::size_mismatch;
  if (load_le<std::uint32_t>(bytes, bytes.size() - kCrcBytes) != crc_of_contents(bytes)) return DecodeStatus::bad_crc;
  if (read.capacities != build) return DecodeStatus::capacity_mismatch;
  if (!counts_fit(read.counts, read.capacities)) return DecodeStatus::count_exceeds_capacity;
  header = read;
  return DecodeStatus::ok;
}

void seal_crc(std::span<std::uint8_t> bytes) { store_le(bytes, bytes.size() - kCrcBytes, crc_of_contents(bytes)); }

}  // namespace leash
