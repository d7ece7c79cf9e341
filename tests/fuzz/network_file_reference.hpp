#pragma once
// The network the memory-file fuzz target starts every input from, and its file: the target checks that a refused
// file leaves it untouched, and the seed corpus starts from its file (and from an empty network's).

#include <cstdint>
#include <span>
#include <vector>

#include "firmware/memory/network_codec.hpp"
#include "firmware/model/network.hpp"
#include "tests/support/small_capacity.hpp"
#include "tests/support/synthetic_network.hpp"

namespace leash::fuzz {

using FuzzCapacity = test::SmallCapacity;
using FuzzNetwork = Network<FuzzCapacity>;

/// Two place cells over three prototypes and two contexts: every section of the format is present, and the file
/// stays about 3 KB, so mutations are cheap.
inline constexpr test::NetworkRecipe kReferenceRecipe{.place_cells = 2, .distinct_views = 3, .contexts = 2, .seed = 1};

/// The file of `network`; empty if it does not encode, which the callers treat as a broken harness.
inline std::vector<std::uint8_t> file_of(const FuzzNetwork& network) {
  std::vector<std::uint8_t> bytes(encoded_size(network));
  if (!encode(network, std::span<std::uint8_t>(bytes)).ok()) bytes.clear();
  return bytes;
}

/// kReferenceRecipe learned into a fresh network; an empty network if the recipe no longer fits FuzzCapacity.
inline FuzzNetwork reference_network() {
  FuzzNetwork network;
  if (!test::learn_synthetic(network, kReferenceRecipe)) network.clear();
  return network;
}

}  // namespace leash::fuzz
