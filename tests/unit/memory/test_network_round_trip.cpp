// The memory codec writes everything the network learned and reads it back bit for bit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "firmware/memory/crc32.hpp"
#include "firmware/memory/network_codec.hpp"
#include "tests/support/older_network_file.hpp"
#include "tests/support/small_capacity.hpp"
#include "tests/unit/memory/network_fixture.hpp"

using namespace leash;
using namespace leash::test;
using Small = Network<SmallCapacity>;

namespace {
const NetworkRecipe kRecipeA{6, 12, 3, 1};
const NetworkRecipe kRecipeB{5, 10, 4, 2};

/// How many couples of `network` some gripper context inhibits.
std::size_t couples_with_gripper_inhibition(const Small& network) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < network.place_cells.size(); ++i) {
    bool inhibited = false;
    for (std::size_t g = 0; g < kGripperNeurons; ++g) inhibited |= network.inhibition.gripper_weight(i, g) > 0.0F;
    count += inhibited ? 1U : 0U;
  }
  return count;
}

/// `network` as an older file holds it: no gripper-context inhibitions, and with `keep_homes` false no home context.
void as_older_network(Small& network, bool keep_homes) {
  for (std::size_t i = 0; i < network.place_cells.size(); ++i) {
    for (std::size_t g = 0; g < kGripperNeurons; ++g) network.inhibition.gripper_weight(i, g) = 0.0F;
    if (!keep_homes) network.couples.restore(i, network.couples.orientation_rad(i), kNone);
  }
}
}  // namespace

TEST_CASE("A learned network survives the round trip exactly") {
  Small original;
  learn(original, kRecipeA);
  REQUIRE(original.landmarks.size() == kRecipeA.distinct_views);
  const std::vector<std::uint8_t> bytes = encode_to_bytes(original);

  SECTION("into a fresh network") {
    Small loaded;
    REQUIRE(decode(std::span<const std::uint8_t>(bytes), loaded) == DecodeStatus::ok);
    require_same_network(original, loaded);
  }
  SECTION("into a network that held another memory, with more contexts: nothing of it remains") {
    Small loaded;
    learn(loaded, kRecipeB);
    REQUIRE(decode(std::span<const std::uint8_t>(bytes), loaded) == DecodeStatus::ok);
    require_same_network(original, loaded);
  }
  SECTION("and behaves the same: equal place-cell activities on a panorama") {
    Small loaded;
    REQUIRE(decode(std::span<const std::uint8_t>(bytes), loaded) == DecodeStatus::ok);
    const Panorama<SmallCapacity> panorama = synthetic_panorama<SmallCapacity>(2, kRecipeA);
    PlaceCells<SmallCapacity>::Activities expected{};
    PlaceCells<SmallCapacity>::Activities actual{};
    original.place_cells.compute(panorama, original.landmarks, expected);
    loaded.place_cells.compute(panorama, loaded.landmarks, actual);
    CHECK(actual == expected);
    CHECK(actual[2] == 1.0F);
  }
}

TEST_CASE("A pending couple is saved with its current orientation and loaded settled") {
  Small original;
  learn(original, kRecipeA);
  original.couples.add(5, 1.25F, 1, true);
  Small loaded;
  REQUIRE(decode(std::span<const std::uint8_t>(encode_to_bytes(original)), loaded) == DecodeStatus::ok);
  CHECK(loaded.couples.orientation_rad(5) == 1.25F);
  CHECK_FALSE(loaded.couples.pending(5));
  CHECK(loaded.couples.home_context(5) == 1);
}

TEST_CASE("A version 2 file loads with every learned field, its couples without gripper-context inhibitions") {
  Small original;
  learn(original, kRecipeA);
  REQUIRE(couples_with_gripper_inhibition(original) > 0);  // which version 2 cannot hold
  const std::vector<std::uint8_t> version2 = older_network_file(encode_to_bytes(original), 2);
  CHECK(version2.size() ==
        encoded_size(original) - kRecipeA.place_cells * network_format::kGripperInhibitionBytes);
  Small loaded;
  REQUIRE(decode(std::span<const std::uint8_t>(version2), loaded) == DecodeStatus::ok);
  as_older_network(original, true);
  require_same_network(original, loaded);
}

TEST_CASE("A version 1 file loads with every learned field, its couples without a home context") {
  Small original;
  learn(original, kRecipeA);
  const std::vector<std::uint8_t> version1 = older_network_file(encode_to_bytes(original), 1);
  CHECK(version1.size() == encoded_size(original) - kRecipeA.place_cells * (network_format::kHomeContextBytes +
                                                                            network_format::kGripperInhibitionBytes));
  Small loaded;
  REQUIRE(decode(std::span<const std::uint8_t>(version1), loaded) == DecodeStatus::ok);
  std::size_t homes = 0;
  for (std::size_t i = 0; i < original.place_cells.size(); ++i) {
    homes += original.couples.home_context(i) != kNone ? 1U : 0U;
  }
  CHECK(homes > 0);  // the recipe gives couples home contexts, which version 1 cannot hold
  as_older_network(original, false);
  require_same_network(original, loaded);
}

TEST_CASE("An empty network is a header and a CRC") {
  const Small empty;
  const std::vector<std::uint8_t> bytes = encode_to_bytes(empty);
  CHECK(bytes.size() == network_format::kMinimumBytes);
  Small loaded;
  learn(loaded, kRecipeB);
  REQUIRE(decode(std::span<const std::uint8_t>(bytes), loaded) == DecodeStatus::ok);
  require_same_network(empty, loaded);
}

TEST_CASE("The header holds its fields at the documented offsets") {
  Small network;
  learn(network, kRecipeA);
  const std::vector<std::uint8_t> bytes = encode_to_bytes(network);
  const std::span<const std::uint8_t> view(bytes);
  const auto u32_at = [view](std::size_t offset) { return load_le<std::uint32_t>(view, offset); };
  using namespace network_format;
  CHECK(std::equal(kMagic.begin(), kMagic.end(), bytes.begin()));
  CHECK(std::string(bytes.begin(), bytes.begin() + 8) == "LEASHNET");
  CHECK(u32_at(kVersionOffset) == 3);
  CHECK(u32_at(kSizeOffset) == bytes.size());
  CHECK(u32_at(kPlaceCellCapacityOffset) == SmallCapacity::place_cells);
  CHECK(u32_at(kPrototypeCapacityOffset) == SmallCapacity::landmark_prototypes);
  CHECK(u32_at(kContextCapacityOffset) == SmallCapacity::contexts);
  CHECK(u32_at(kLandmarksPerPlaceOffset) == SmallCapacity::landmarks_per_place);
  CHECK(u32_at(kLocalViewSizeOffset) == LocalView::kSize);
  CHECK(u32_at(kContextInputsOffset) == context_input_size<SmallCapacity>);
  CHECK(u32_at(kPrototypeCountOffset) == kRecipeA.distinct_views);
  CHECK(u32_at(kPlaceCellCountOffset) == kRecipeA.place_cells);
  CHECK(u32_at(kContextCountOffset) == kRecipeA.contexts);
  CHECK(u32_at(bytes.size() - kCrcBytes) == crc32(view.first(bytes.size() - kCrcBytes)));
  // The first place cell follows the prototypes: its landmark count, then its first (prototype, azimuth) pair.
  const std::size_t first_cell = kHeaderBytes + kRecipeA.distinct_views * kPrototypeBytes;
  CHECK(load_le<std::uint16_t>(view, first_cell) == SmallCapacity::landmarks_per_place);
  CHECK(load_le<std::uint16_t>(view, first_cell + kLandmarkCountBytes) == network.place_cells.cell(0)[0].prototype);
  CHECK(view[first_cell + kLandmarkCountBytes + 2] == network.place_cells.cell(0)[0].azimuth_neuron);
}

TEST_CASE("encode needs encoded_size bytes and writes nothing into a smaller buffer") {
  Small network;
  learn(network, kRecipeA);
  const std::size_t size = encoded_size(network);
  std::vector<std::uint8_t> small(size - 1, 0xAA);
  const EncodeResult too_small = encode(network, std::span<std::uint8_t>(small));
  CHECK(too_small.status == EncodeStatus::buffer_too_small);
  CHECK(too_small.size_bytes == size);
  CHECK(std::all_of(small.begin(), small.end(), [](std::uint8_t byte) { return byte == 0xAA; }));

  std::vector<std::uint8_t> large(size + 10, 0xAA);
  const EncodeResult fits = encode(network, std::span<std::uint8_t>(large));
  CHECK(fits.ok());
  CHECK(fits.size_bytes == size);
  CHECK(std::all_of(large.begin() + static_cast<std::ptrdiff_t>(size), large.end(),
                    [](std::uint8_t byte) { return byte == 0xAA; }));
}

TEST_CASE("encode refuses a network that decode would reject") {
  Small network;
  learn(network, kRecipeA);
  std::vector<std::uint8_t> bytes(encoded_size(network));
  network.couples.restore(3, std::numeric_limits<float>::quiet_NaN(), kNone);
  CHECK(encode(network, std::span<std::uint8_t>(bytes)).status == EncodeStatus::invalid_content);
  network.couples.restore(3, 0.5F, static_cast<int>(kRecipeA.contexts));  // a home context not in the file
  CHECK(encode(network, std::span<std::uint8_t>(bytes)).status == EncodeStatus::invalid_content);
  network.couples.restore(3, 0.5F, kNone);
  network.landmarks.mutable_prototype(0).values[7] = 1.5F;
  CHECK(encode(network, std::span<std::uint8_t>(bytes)).status == EncodeStatus::invalid_content);
}

TEST_CASE("DefaultCapacity: 300 prototypes, 100 place cells of N_L = 48 landmarks, 200 contexts") {
  // Heap-allocated: a DefaultCapacity network is a few megabytes.
  const auto original = std::make_unique<Network<DefaultCapacity>>();
  learn(*original, NetworkRecipe{100, 300, 200, 3});
  REQUIRE(original->landmarks.size() == 300);
  const std::vector<std::uint8_t> bytes = encode_to_bytes(*original);
  // 52 header + 300 x 1024 prototypes + 100 x (2 + 48 x 3 + 4 + 2 + 3 x 4) place cells
  // + 200 x (261 + 100 + 1) x 4 weights + 4 CRC
  CHECK(bytes.size() == 52 + 300 * 1024 + 100 * 164 + 200 * 362 * 4 + 4);
  CHECK(bytes.size() == 613'256);
  // 52 + 1024 x 1024 + 256 x 164 + 512 x (261 + 256 + 1) x 4 + 4
  CHECK(max_encoded_size<DefaultCapacity> == 2'151'480);

  const auto loaded = std::make_unique<Network<DefaultCapacity>>();
  REQUIRE(decode(std::span<const std::uint8_t>(bytes), *loaded) == DecodeStatus::ok);
  require_same_network(*original, *loaded);
}
