// Place cells: recruitment on a panorama, and a copy of a known place for a second couple on it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <memory>

#include "firmware/model/network.hpp"
#include "tests/support/small_capacity.hpp"
#include "tests/support/synthetic_network.hpp"

using namespace leash;
using Capacity = leash::test::SmallCapacity;
using Layer = std::array<float, Capacity::place_cells>;

namespace {
constexpr std::size_t kCells = 4;
const test::NetworkRecipe kRecipe{.place_cells = kCells, .distinct_views = 4, .contexts = 0, .seed = 7};

/// kCells place cells, each recruited on its own synthetic panorama.
std::unique_ptr<Network<Capacity>> network_of_places() {
  auto network = std::make_unique<Network<Capacity>>();
  for (std::size_t c = 0; c < kCells; ++c) {
    int index = kNone;
    REQUIRE(network->place_cells.recruit(test::synthetic_panorama<Capacity>(c, kRecipe), network->landmarks, index) ==
            PlaceRecruitment::recruited);
  }
  return network;
}
}  // namespace

TEST_CASE("a copied place cell stores its source's landmarks and answers exactly as it on every panorama") {
  auto network = network_of_places();
  const std::size_t prototypes = network->landmarks.size();
  int copy = kNone;
  REQUIRE(network->place_cells.recruit_copy(2, copy) == PlaceRecruitment::recruited);
  CHECK(copy == static_cast<int>(kCells));
  CHECK(network->landmarks.size() == prototypes);  // no prototype is learned for a place already known

  const auto& source_cell = network->place_cells.cell(2);
  const auto& copy_cell = network->place_cells.cell(static_cast<std::size_t>(copy));
  CHECK(source_cell.size() == Capacity::landmarks_per_place);
  CHECK(std::equal(copy_cell.begin(), copy_cell.end(), source_cell.begin(), source_cell.end()));
  CHECK(network->place_cells.same_place(2, static_cast<std::size_t>(copy)));
  CHECK(network->place_cells.same_place(static_cast<std::size_t>(copy), 2));
  CHECK_FALSE(network->place_cells.same_place(1, static_cast<std::size_t>(copy)));
  CHECK_FALSE(network->place_cells.same_place(1, 2));
  // At the source's own spot and at every other learned spot the two activities are equal, bit for bit.
  Layer raw{};
  for (std::size_t c = 0; c < kCells; ++c) {
    network->place_cells.compute(test::synthetic_panorama<Capacity>(c, kRecipe), network->landmarks, raw);
    CHECK(raw[static_cast<std::size_t>(copy)] == raw[2]);
  }
  network->place_cells.compute(test::synthetic_panorama<Capacity>(2, kRecipe), network->landmarks, raw);
  CHECK(raw[2] > raw[0]);
}

TEST_CASE("a copy wins the competition where its source is inhibited, or in its home context") {
  auto network = network_of_places();
  int copy = kNone;
  REQUIRE(network->place_cells.recruit_copy(2, copy) == PlaceRecruitment::recruited);
  const auto copy_index = static_cast<std::size_t>(copy);
  constexpr int kHome = 4;
  network->couples.restore(2, 1.0F, kNone);
  network->couples.restore(copy_index, 2.5F, kHome);

  Layer raw{};
  network->place_cells.compute(test::synthetic_panorama<Capacity>(2, kRecipe), network->landmarks, raw);
  Layer inhibition{};
  Layer biased{};
  const std::size_t cells = network->place_cells.size();
  const Competition free = network->couples.compete(raw, inhibition, cells, kNone, biased);
  CHECK(free.winner == 2);  // a tie with the copy goes to the lower index: the original place keeps its couple
  CHECK(free.desired_orientation_rad == 1.0F);
  CHECK(network->couples.compete(raw, inhibition, cells, kHome - 1, biased).winner == 2);

  const Competition at_home = network->couples.compete(raw, inhibition, cells, kHome, biased);
  CHECK(at_home.winner == copy);  // the situation it was taught in
  CHECK(at_home.desired_orientation_rad == 2.5F);
  CHECK(at_home.winner_activity == free.winner_activity);

  inhibition[2] = 1.0F;
  const Competition refined = network->couples.compete(raw, inhibition, cells, kNone, biased);
  CHECK(refined.winner == copy);
  CHECK(refined.desired_orientation_rad == 2.5F);
  CHECK(refined.winner_activity == free.winner_activity);

  // The home context only breaks ties: an inhibited copy loses at home too.
  inhibition[2] = 0.0F;
  inhibition[copy_index] = 0.5F;
  CHECK(network->couples.compete(raw, inhibition, cells, kHome, biased).winner == 2);
}

TEST_CASE("a full place-cell memory refuses a copy and is left unchanged") {
  auto network = std::make_unique<Network<Capacity>>();
  int index = kNone;
  std::size_t recruited = 0;
  while (!network->place_cells.full()) {
    REQUIRE(network->place_cells.recruit(test::synthetic_panorama<Capacity>(recruited, kRecipe), network->landmarks,
                                         index) == PlaceRecruitment::recruited);
    ++recruited;
  }
  CHECK(network->place_cells.recruit_copy(0, index) == PlaceRecruitment::place_cells_full);
  CHECK(index == kNone);
  CHECK(network->place_cells.size() == recruited);
}

TEST_CASE("PC^R equals the brute-force comparison of every landmark with every prototype, bit for bit") {
  // The place-cell update skips the 256-value comparison of a pair whose ring sums already rule out the
  // recognition floor; the result must be what comparing every pair gives. Each learned view blended with an
  // unrelated one (mean |x - y| about 1/3) is recognised above the floor up to a blend of about 0.6, and not beyond.
  const test::NetworkRecipe recipe{.place_cells = kCells, .distinct_views = 64, .contexts = 0, .seed = 11};
  Network<Capacity> network;
  for (std::size_t c = 0; c < kCells; ++c) {
    int index = kNone;
    REQUIRE(network.place_cells.recruit(test::synthetic_panorama<Capacity>(c, recipe), network.landmarks, index) ==
            PlaceRecruitment::recruited);
  }
  const AzimuthTuning tuning(PlaceCellParameters{}.azimuth_sigma_neurons);
  Layer raw{};
  int partial = 0;
  for (std::size_t c = 0; c < kCells; ++c) {
    for (const float blend : {0.0F, 0.2F, 0.4F, 0.55F, 0.7F, 0.9F}) {
      Panorama<Capacity> panorama = test::synthetic_panorama<Capacity>(c, recipe);
      for (std::size_t m = 0; m < panorama.size(); ++m) {
        const LocalView unrelated = test::synthetic_view(static_cast<std::uint32_t>(7919U + 131U * c + m));
        for (std::size_t k = 0; k < LocalView::kSize; ++k) {
          panorama[m].view.values[k] = (1.0F - blend) * panorama[m].view.values[k] + blend * unrelated.values[k];
        }
      }
      network.place_cells.compute(panorama, network.landmarks, raw);
      for (std::size_t i = 0; i < kCells; ++i) {
        float sum = 0.0F;
        for (const auto& stored : network.place_cells.cell(i)) {
          float best = 0.0F;
          for (const Landmark& landmark : panorama) {
            const float recognition = network.landmarks.recognition(
                local_view_similarity(landmark.view, network.landmarks.prototype(stored.prototype)));
            best = std::max(best, recognition * tuning.response(stored.azimuth_neuron,
                                                                azimuth_neuron(landmark.azimuth_rad)));
          }
          sum += best;
        }
        const float expected = sum / static_cast<float>(network.place_cells.cell(i).size());
        CHECK(raw[i] == expected);
        partial += raw[i] > 0.0F && raw[i] < 0.9F ? 1 : 0;
      }
    }
  }
  CHECK(partial > 4);  // recognitions between the floor and 1, not only all or nothing
}
