#pragma once
// The fixed 52-byte header of a network file and the checks that need nothing but the header and the CRC
// (docs/memory-format.md). The variable payload after it is walked by network_codec.hpp.
//
//   offset  size  field
//        0     8  magic "LEASHNET"
//        8     4  format version (3; versions 1 and 2 are read too)
//       12     4  size of the whole file in bytes, CRC included
//       16     4  capacity: place cells
//       20     4  capacity: landmark prototypes
//       24     4  capacity: contexts
//       28     4  capacity: landmarks per place  
//       32     4  LocalView::kSize (values per prototype)
//       36     4  context input size (place cells + 2 obstacle + 3 gripper neurons)
//       40     4  count in use: landmark prototypes
//       44     4  count in use: place cells
//       48     4  count in use: contexts
// Every field after the magic is a little-endian u32.
//
// The file size is in the header so that a truncated file or one with trailing bytes is told apart from a
// corrupted one before any count is trusted, and the CRC is found without walking unchecked data.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/common/capacity.hpp"
#include "firmware/memory/codec_status.hpp"
#include "firmware/vision/local_view.hpp"

namespace leash {

/// The capacities a file was written with. A build loads only a file whose capacities equal its own: every index
/// and every weight matrix is laid out by them.
struct FormatCapacities {
  std::uint32_t place_cells = 0;
  std::uint32_t landmark_prototypes = 0;
  std::uint32_t contexts = 0;
  std::uint32_t landmarks_per_place = 0;
  std::uint32_t local_view_size = 0;
  std::uint32_t context_inputs = 0;

  bool operator==(const FormatCapacities&) const = default;
};

template <class Capacity>
inline constexpr FormatCapacities format_capacities = {
    static_cast<std::uint32_t>(Capacity::place_cells),
    static_cast<std::uint32_t>(Capacity::landmark_prototypes),
    static_cast<std::uint32_t>(Capacity::contexts),
    static_cast<std::uint32_t>(Capacity::landmarks_per_place),
    static_cast<std::uint32_t>(LocalView::kSize),
    static_cast<std::uint32_t>(context_input_size<Capacity>),
};

/// How much of each capacity the saved network uses.
struct NetworkCounts {
  std::uint32_t prototypes = 0;
  std::uint32_t place_cells = 0;
  std::uint32_t contexts = 0;
};

struct NetworkHeader {
  std::uint32_t format_version = 0;
  std::uint32_t size_bytes = 0;
  FormatCapacities capacities;
  NetworkCounts counts;
};

namespace network_format {

inline constexpr std::array<std::uint8_t, 8> kMagic = {'L', 'E', 'A', 'S', 'H', 'N', 'E', 'T'};
/// The version encode() writes; decode() reads every version from kOldestVersion on.
inline constexpr std::uint32_t kVersion = 3;
inline constexpr std::uint32_t kOldestVersion = 1;
/// The first version whose couples carry a home context (version 1 files load with none).
inline constexpr std::uint32_t kHomeContextVersion = 2;
/// The first version whose couples carry the gripper contexts' inhibitions (older files load with none).
inline constexpr std::uint32_t kGripperContextVersion = 3;

inline constexpr std::size_t kVersionOffset = 8;
inline constexpr std::size_t kSizeOffset = 12;
inline constexpr std::size_t kPlaceCellCapacityOffset = 16;
inline constexpr std::size_t kPrototypeCapacityOffset = 20;
inline constexpr std::size_t kContextCapacityOffset = 24;
inline constexpr std::size_t kLandmarksPerPlaceOffset = 28;
inline constexpr std::size_t kLocalViewSizeOffset = 32;
inline constexpr std::size_t kContextInputsOffset = 36;
inline constexpr std::size_t kPrototypeCountOffset = 40;
inline constexpr std::size_t kPlaceCellCountOffset = 44;
inline constexpr std::size_t kContextCountOffset = 48;
inline constexpr std::size_t kHeaderBytes = 52;

inline constexpr std::size_t kCrcBytes = 4;
/// An empty network: a header and a CRC.
inline constexpr std::size_t kMinimumBytes = kHeaderBytes + kCrcBytes;

// Payload elements (network_codec.hpp).
inline constexpr std::size_t kFloatBytes = 4;
inline constexpr std::size_t kPrototypeBytes = LocalView::kSize * kFloatBytes;
inline constexpr std::size_t kLandmarkCountBytes = 2;   ///< u16 landmarks in a place cell
inline constexpr std::size_t kStoredLandmarkBytes = 3;  ///< u16 prototype index, u8 azimuth neuron
inline constexpr std::size_t kHomeContextBytes = 2;     ///< u16 home context of a couple (version 2)
/// f32 w^G of a couple for each gripper width (version 3)
inline constexpr std::size_t kGripperInhibitionBytes = kGripperNeurons * kFloatBytes;
inline constexpr std::uint16_t kNoHomeContext = 0xFFFF;  ///< the couple was recruited with no context active

}  // namespace network_format

/// Writes `header` into the first kHeaderBytes of `out` (precondition: out.size() >= kHeaderBytes).
void store_header(const NetworkHeader& header, std::span<std::uint8_t> out);

/// Checks, in this order, everything that needs only the header and the CRC, and fills `header` when ok:
///   too_short               fewer than kMinimumBytes
///   bad_magic               not our file at all
///   unsupported_version     not kOldestVersion..kVersion; checked before the size and the CRC, which another
///                           version may place elsewhere
///   size_mismatch           the header's size differs from bytes.size()
///   bad_crc                 anything else corrupted, including the capacity and count fields
///   capacity_mismatch       an intact file from a build with other capacities than `build`
///   count_exceeds_capacity  a count in use over its capacity
[[nodiscard]] DecodeStatus check_header_and_crc(std::span<const std::uint8_t> bytes, const FormatCapacities& build,
                                                NetworkHeader& header);

/// Writes into the last kCrcBytes of `bytes` the CRC-32 of all the bytes before them
/// (precondition: bytes.size() >= kCrcBytes).
void seal_crc(std::span<std::uint8_t> bytes);

}  // namespace leash
