#pragma once
// Saves and loads the learned network (firmware/model/network.hpp) as bytes: the persistence format of
// docs/memory-format.md, without heap or I/O, so the same code runs on the robot and in any host tool.
//
//   std::size_t  encoded_size(network)        the bytes encode() writes
//   EncodeResult encode(network, out)          the file image, CRC-sealed; refuses a network decode() would reject
//   DecodeStatus validate<Capacity>(bytes)     whether decode() would accept the bytes; writes nothing
//   DecodeStatus decode(bytes, network)        replaces the network with the file's; on any error it is untouched
//
// Layout, all little-endian and written byte by byte, f32 = IEEE 754 binary32 bit pattern:
//   header           52 bytes, network_header.hpp
//   prototypes       prototype_count x 256 f32 in [0, 1]                       LandmarkMemory
//   place cells      place_cell_count x {                                      PlaceCells, Couples
//                      u16 n <= landmarks_per_place
//                      n x { u16 prototype < prototype_count, u8 azimuth neuron < 72 }
//                      f32 orientation_rad, finite
//                      u16 home context < context_count, or 0xFFFF: none    (version 2; version 1 has no
//                                                                             home context: loaded as none)
//                      3 x f32 in [0, 1]: w^G_ig, g = open, small, big }     (version 3; older: loaded as 0)
//   context weights  context_count x context_inputs f32, finite: w^C_jk with k fastest
//   inhibition       context_count x place_cell_count f32, finite: w^I_ij with i fastest
//   vigilance        context_count f32, finite: w^V_j
//   crc              u32 CRC-32 of every byte before it
//
// Only what is in use is stored. The rest of each array is zero in a live network (weights are only ever learned
// for recruited cells and contexts) and after decode(), which starts from clear().
// Not stored: the parameters (they come from the configuration), short-term state (activities, the current
// inhibition layer, the memory of wrong couples) and whether a couple is pending: a couple saved during an
// interaction is loaded settled, with the orientation it had.
//
// decode() walks the payload twice with one routine: first only to check it, then, when everything is valid, to
// write it into the cleared network. A bad file therefore can never leave a half-loaded network.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "firmware/memory/codec_status.hpp"
#include "firmware/memory/little_endian.hpp"
#include "firmware/memory/network_header.hpp"
#include "firmware/model/azimuth_code.hpp"
#include "firmware/model/network.hpp"

namespace leash {

/// The largest file a build can write: every capacity in use, every place cell full.
template <class Capacity>
inline constexpr std::size_t max_encoded_size =
    network_format::kHeaderBytes + Capacity::landmark_prototypes * network_format::kPrototypeBytes +
    Capacity::place_cells * (network_format::kLandmarkCountBytes +
                             Capacity::landmarks_per_place * network_format::kStoredLandmarkBytes +
                             network_format::kFloatBytes + network_format::kHomeContextBytes +
                             network_format::kGripperInhibitionBytes) +
    Capacity::contexts * (context_input_size<Capacity> + Capacity::place_cells + 1) * network_format::kFloatBytes +
    network_format::kCrcBytes;

namespace memory_detail {

template <class Capacity>
constexpr void check_capacity_fits_format() {
  static_assert(Capacity::landmark_prototypes <= std::numeric_limits<std::uint16_t>::max() + 1U,
                "prototype indices are stored as u16");
  static_assert(Capacity::landmarks_per_place <= std::numeric_limits<std::uint16_t>::max(),
                "a place cell's landmark count is stored as u16");
  static_assert(Capacity::contexts < network_format::kNoHomeContext, "a home context is stored as u16");
  static_assert(max_encoded_size<Capacity> <= std::numeric_limits<std::uint32_t>::max(),
                "the file size is stored as u32");
}

inline bool is_unit_value(float value) { return value >= 0.0F && value <= 1.0F; }  // false for NaN
inline bool is_finite_value(float value) { return std::isfinite(value); }

inline std::span<const std::uint8_t> payload_of(std::span<const std::uint8_t> bytes) {
  return bytes.subspan(network_format::kHeaderBytes,
                       bytes.size() - network_format::kHeaderBytes - network_format::kCrcBytes);
}

/// A rows x columns block of f32, columns fastest, each of which must pass `valid`. `destination(row, column)`
/// is where a value goes in the writing pass, nullptr in the checking pass.
template <class Destination>
DecodeStatus walk_floats(ByteReader& reader, std::size_t rows, std::size_t columns, bool (*valid)(float),
                         Destination destination) {
  for (std::size_t row = 0; row < rows; ++row) {
    for (std::size_t column = 0; column < columns; ++column) {
      float value = 0.0F;
      if (!reader.read(value)) return DecodeStatus::size_mismatch;
      if (!valid(value)) return DecodeStatus::invalid_content;
      if (float* const target = destination(row, column); target != nullptr) *target = value;
    }
  }
  return DecodeStatus::ok;
}

template <class Capacity>
DecodeStatus walk_place_cell(ByteReader& reader, std::size_t cell, std::uint32_t format_version,
                             const NetworkCounts& counts, Network<Capacity>* target) {
  std::uint16_t landmark_count = 0;
  if (!reader.read(landmark_count)) return DecodeStatus::size_mismatch;
  if (landmark_count > Capacity::landmarks_per_place) return DecodeStatus::count_exceeds_capacity;
  if (target != nullptr) target->place_cells.mutable_cell(cell).resize(landmark_count);
  for (std::size_t l = 0; l < landmark_count; ++l) {
    typename PlaceCells<Capacity>::StoredLandmark stored;
    if (!reader.read(stored.prototype) || !reader.read(stored.azimuth_neuron)) return DecodeStatus::size_mismatch;
    if (stored.prototype >= counts.prototypes || stored.azimuth_neuron >= kAzimuthNeurons) {
      return DecodeStatus::invalid_content;
    }
    if (target != nullptr) target->place_cells.mutable_cell(cell)[l] = stored;
  }
  float orientation_rad = 0.0F;
  const DecodeStatus status = walk_floats(reader, 1, 1, is_finite_value,
                                          [&orientation_rad](std::size_t, std::size_t) { return &orientation_rad; });
  if (status != DecodeStatus::ok) return status;
  std::uint16_t home_context = network_format::kNoHomeContext;
  if (format_version >= network_format::kHomeContextVersion) {
    if (!reader.read(home_context)) return DecodeStatus::size_mismatch;
    if (home_context != network_format::kNoHomeContext && home_context >= counts.contexts) {
      return DecodeStatus::invalid_content;
    }
  }
  if (target != nullptr) {
    target->couples.restore(cell, orientation_rad,
                            home_context == network_format::kNoHomeContext ? kNone : static_cast<int>(home_context));
  }
  if (format_version < network_format::kGripperContextVersion) return DecodeStatus::ok;
  return walk_floats(reader, 1, kGripperNeurons, is_unit_value, [target, cell](std::size_t, std::size_t g) {
    return target != nullptr ? &target->inhibition.gripper_weight(cell, g) : nullptr;
  });
}

/// The one walk over the payload (the layout above). With target == nullptr it only checks; with a target, which
/// the caller has cleared, it also writes. The caller has checked the header, so every count is within capacity.
template <class Capacity>
DecodeStatus walk_payload(std::span<const std::uint8_t> payload, const NetworkHeader& header,
                          Network<Capacity>* target) {
  const NetworkCounts& counts = header.counts;
  ByteReader reader(payload);
  if (target != nullptr) {
    target->landmarks.restore(counts.prototypes);
    target->place_cells.restore(counts.place_cells);
    target->contexts.restore(counts.contexts);
  }
  DecodeStatus status =
      walk_floats(reader, counts.prototypes, LocalView::kSize, is_unit_value, [target](std::size_t p, std::size_t k) {
        return target != nullptr ? &target->landmarks.mutable_prototype(p).values[k] : nullptr;
      });
  if (status != DecodeStatus::ok) return status;
  for (std::size_t i = 0; i < counts.place_cells; ++i) {
    status = walk_place_cell(reader, i, header.format_version, counts, target);
    if (status != DecodeStatus::ok) return status;
  }
  status = walk_floats(reader, counts.contexts, context_input_size<Capacity>, is_finite_value,
                       [target](std::size_t j, std::size_t k) {
                         return target != nullptr ? &target->contexts.weight(k, j) : nullptr;
                       });
  if (status != DecodeStatus::ok) return status;
  status = walk_floats(reader, counts.contexts, counts.place_cells, is_finite_value,
                       [target](std::size_t j, std::size_t i) {
                         return target != nullptr ? &target->inhibition.weight(i, j) : nullptr;
                       });
  if (status != DecodeStatus::ok) return status;
  status = walk_floats(reader, counts.contexts, 1, is_finite_value, [target](std::size_t j, std::size_t) {
    return target != nullptr ? &target->vigilance.weight(j) : nullptr;
  });
  if (status != DecodeStatus::ok) return status;
  return reader.remaining() == 0 ? DecodeStatus::ok : DecodeStatus::size_mismatch;
}

/// The header and CRC checks, then the checking walk; fills `header` when ok.
template <class Capacity>
DecodeStatus check(std::span<const std::uint8_t> bytes, NetworkHeader& header) {
  check_capacity_fits_format<Capacity>();
  const DecodeStatus status = check_header_and_crc(bytes, format_capacities<Capacity>, header);
  if (status != DecodeStatus::ok) return status;
  return walk_payload<Capacity>(payload_of(bytes), header, nullptr);
}

template <class Capacity>
NetworkCounts counts_of(const Network<Capacity>& network) {
  return {static_cast<std::uint32_t>(network.landmarks.size()), static_cast<std::uint32_t>(network.place_cells.size()),
          static_cast<std::uint32_t>(network.contexts.size())};
}

template <class Capacity>
void write_payload(const Network<Capacity>& network, ByteWriter& writer) {
  const NetworkCounts counts = counts_of(network);
  for (std::size_t p = 0; p < counts.prototypes; ++p) {
    for (const float value : network.landmarks.prototype(p).values) writer.write(value);
  }
  for (std::size_t i = 0; i < counts.place_cells; ++i) {
    const auto& cell = network.place_cells.cell(i);
    writer.write(static_cast<std::uint16_t>(cell.size()));
    for (const auto& stored : cell) {
      writer.write(stored.prototype);
      writer.write(stored.azimuth_neuron);
    }
    writer.write(network.couples.orientation_rad(i));
    const int home_context = network.couples.home_context(i);
    writer.write(home_context == kNone ? network_format::kNoHomeContext : static_cast<std::uint16_t>(home_context));
    for (std::size_t g = 0; g < kGripperNeurons; ++g) writer.write(network.inhibition.gripper_weight(i, g));
  }
  for (std::size_t j = 0; j < counts.contexts; ++j) {
    for (std::size_t k = 0; k < context_input_size<Capacity>; ++k) writer.write(network.contexts.weight(k, j));
  }
  for (std::size_t j = 0; j < counts.contexts; ++j) {
    for (std::size_t i = 0; i < counts.place_cells; ++i) writer.write(network.inhibition.weight(i, j));
  }
  for (std::size_t j = 0; j < counts.contexts; ++j) writer.write(network.vigilance.weight(j));
}

}  // namespace memory_detail

template <class Capacity>
[[nodiscard]] std::size_t encoded_size(const Network<Capacity>& network) {
  using namespace network_format;
  std::size_t size = kHeaderBytes + network.landmarks.size() * kPrototypeBytes;
  for (std::size_t i = 0; i < network.place_cells.size(); ++i) {
    size += kLandmarkCountBytes + network.place_cells.cell(i).size() * kStoredLandmarkBytes + kFloatBytes +
            kHomeContextBytes + kGripperInhibitionBytes;
  }
  const std::size_t contexts = network.contexts.size();
  size += contexts * (context_input_size<Capacity> + network.place_cells.size() + 1) * kFloatBytes;
  return size + kCrcBytes;
}

template <class Capacity>
[[nodiscard]] DecodeStatus validate(std::span<const std::uint8_t> bytes) {
  NetworkHeader header;
  return memory_detail::check<Capacity>(bytes, header);
}

template <class Capacity>
[[nodiscard]] EncodeResult encode(const Network<Capacity>& network, std::span<std::uint8_t> out) {
  memory_detail::check_capacity_fits_format<Capacity>();
  const std::size_t size = encoded_size(network);
  if (out.size() < size) return {EncodeStatus::buffer_too_small, size};
  const std::span<std::uint8_t> file = out.first(size);
  store_header({network_format::kVersion, static_cast<std::uint32_t>(size), format_capacities<Capacity>,
                memory_detail::counts_of(network)},
               file);
  ByteWriter payload(file.subspan(network_format::kHeaderBytes, size - network_format::kMinimumBytes));
  memory_detail::write_payload(network, payload);
  seal_crc(file);
  if (validate<Capacity>(file) != DecodeStatus::ok) return {EncodeStatus::invalid_content, size};
  return {EncodeStatus::ok, size};
}

template <class Capacity>
[[nodiscard]] DecodeStatus decode(std::span<const std::uint8_t> bytes, Network<Capacity>& network) {
  NetworkHeader header;
  const DecodeStatus status = memory_detail::check<Capacity>(bytes, header);
  if (status != DecodeStatus::ok) return status;
  network.clear();
  return memory_detail::walk_payload<Capacity>(memory_detail::payload_of(bytes), header, &network);
}

}  // namespace leash
