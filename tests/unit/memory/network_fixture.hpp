#pragma once
// Networks with real content for the memory tests, learned through the model's own paths (PlaceCells::recruit,
// ContextLayer::update, InhibitionLayer::update, ContextualVigilance::learn), and helpers to compare and to
// craft files.

#include <catch2/catch.hpp>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "firmware/common/angles.hpp"
#include "firmware/memory/little_endian.hpp"
#include "firmware/memory/network_codec.hpp"
#include "firmware/model/network.hpp"
#include "tests/support/synthetic_network.hpp"

namespace leash::test {

/// learn_synthetic, failing the test when the recipe does not fit.
template <class Capacity>
void learn(Network<Capacity>& network, const NetworkRecipe& recipe) {
  REQUIRE(learn_synthetic(network, recipe));
}

template <class Capacity>
std::vector<std::uint8_t> encode_to_bytes(const Network<Capacity>& network) {
  std::vector<std::uint8_t> bytes(encoded_size(network));
  const EncodeResult result = encode(network, std::span<std::uint8_t>(bytes));
  REQUIRE(result.ok());
  REQUIRE(result.size_bytes == bytes.size());
  return bytes;
}

inline bool same_bits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

/// Every learned field, over the whole capacity for the weight arrays, so that stale values beyond the counts in
/// use are caught too.
template <class Capacity>
void require_same_network(const Network<Capacity>& a, const Network<Capacity>& b) {
  REQUIRE(a.landmarks.size() == b.landmarks.size());
  for (std::size_t p = 0; p < a.landmarks.size(); ++p) {
    for (std::size_t k = 0; k < LocalView::kSize; ++k) {
      REQUIRE(same_bits(a.landmarks.prototype(p).values[k], b.landmarks.prototype(p).values[k]));
    }
  }
  REQUIRE(a.place_cells.size() == b.place_cells.size());
  for (std::size_t i = 0; i < a.place_cells.size(); ++i) {
    const auto& cell_a = a.place_cells.cell(i);
    const auto& cell_b = b.place_cells.cell(i);
    REQUIRE(cell_a.size() == cell_b.size());
    for (std::size_t l = 0; l < cell_a.size(); ++l) {
      REQUIRE(cell_a[l].prototype == cell_b[l].prototype);
      REQUIRE(cell_a[l].azimuth_neuron == cell_b[l].azimuth_neuron);
    }
    REQUIRE(same_bits(a.couples.orientation_rad(i), b.couples.orientation_rad(i)));
    REQUIRE(a.couples.pending(i) == b.couples.pending(i));
    REQUIRE(a.couples.home_context(i) == b.couples.home_context(i));
  }
  for (std::size_t i = 0; i < Capacity::place_cells; ++i) {
    for (std::size_t g = 0; g < kGripperNeurons; ++g) {
      REQUIRE(same_bits(a.inhibition.gripper_weight(i, g), b.inhibition.gripper_weight(i, g)));
    }
  }
  REQUIRE(a.contexts.size() == b.contexts.size());
  for (std::size_t j = 0; j < Capacity::contexts; ++j) {
    for (std::size_t k = 0; k < context_input_size<Capacity>; ++k) {
      REQUIRE(same_bits(a.contexts.weight(k, j), b.contexts.weight(k, j)));
    }
    for (std::size_t i = 0; i < Capacity::place_cells; ++i) {
      REQUIRE(same_bits(a.inhibition.weight(i, j), b.inhibition.weight(i, j)));
    }
    REQUIRE(same_bits(a.vigilance.weight(j), b.vigilance.weight(j)));
  }
}

template <class T>
void overwrite(std::vector<std::uint8_t>& bytes, std::size_t offset, T value) {
  store_le(std::span<std::uint8_t>(bytes), offset, value);
}
inline void overwrite(std::vector<std::uint8_t>& bytes, std::size_t offset, float value) {
  overwrite(bytes, offset, std::bit_cast<std::uint32_t>(value));
}

/// Gives a crafted file a correct CRC, so that the check under test, not the CRC, is what rejects it.
inline void reseal(std::vector<std::uint8_t>& bytes) { seal_crc(std::span<std::uint8_t>(bytes)); }

}  // namespace leash::test
