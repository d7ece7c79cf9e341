// Place cells: recruitment on a panorama, and a copy of a known place for a second couple on it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <memory>

#include "firmware/model/network.hpp"
#include "firmware/vision/panorama.hpp"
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

namespace {
/// PC^R of cell i as the header defines it, comparing every landmark with every stored prototype.
float brute_force_activity(const Network<Capacity>& network, const Panorama<Capacity>& panorama, std::size_t i) {
  const AzimuthTuning tuning(PlaceCellParameters{}.azimuth_sigma_neurons);
  float sum = 0.0F;
  for (const auto& stored : network.place_cells.cell(i)) {
    float best = 0.0F;
    for (const Landmark& landmark : panorama) {
      const float recognition = network.landmarks.recognition(
          local_view_similarity(landmark.view, network.landmarks.prototype(stored.prototype)));
      best = std::max(best, recognition * tuning.response(stored.azimuth_neuron, azimuth_neuron(landmark.azimuth_rad)));
    }
    sum += best;
  }
  return sum / static_cast<float>(network.place_cells.cell(i).size());
}

/// Place c's synthetic panorama with every view blended toward an unrelated one: a blend of 0 is the learned
/// view, and (mean |x - y| about 1/3) it is recognised above the floor up to a blend of about 0.6, not beyond.
Panorama<Capacity> blended_panorama(std::size_t c, const test::NetworkRecipe& recipe, float blend) {
  Panorama<Capacity> panorama = test::synthetic_panorama<Capacity>(c, recipe);
  for (std::size_t m = 0; m < panorama.size(); ++m) {
    const LocalView unrelated = test::synthetic_view(static_cast<std::uint32_t>(7919U + 131U * c + m));
    for (std::size_t k = 0; k < LocalView::kSize; ++k) {
      panorama[m].view.values[k] = (1.0F - blend) * panorama[m].view.values[k] + blend * unrelated.values[k];
    }
  }
  return panorama;
}

const test::NetworkRecipe kManyViews{.place_cells = kCells, .distinct_views = 64, .contexts = 0, .seed = 11};

std::unique_ptr<Network<Capacity>> network_of_many_views(std::size_t cells) {
  auto network = std::make_unique<Network<Capacity>>();
  for (std::size_t c = 0; c < cells; ++c) {
    int index = kNone;
    REQUIRE(network->place_cells.recruit(test::synthetic_panorama<Capacity>(c, kManyViews), network->landmarks,
                                         index) == PlaceRecruitment::recruited);
  }
  return network;
}
}  // namespace

TEST_CASE("PC^R equals the brute-force comparison of every landmark with every prototype, bit for bit") {
  // The place-cell update skips the float comparison of a pair whose 8-bit copies already rule out the
  // recognition floor, and visits only the landmarks that recognise a prototype at all; the result must be what
  // comparing every pair gives.
  auto network = network_of_many_views(kCells);
  Layer raw{};
  int partial = 0;
  for (std::size_t c = 0; c < kCells; ++c) {
    for (const float blend : {0.0F, 0.2F, 0.4F, 0.55F, 0.7F, 0.9F}) {
      const Panorama<Capacity> panorama = blended_panorama(c, kManyViews, blend);
      network->place_cells.compute(panorama, network->landmarks, raw);
      for (std::size_t i = 0; i < kCells; ++i) {
        CHECK(raw[i] == brute_force_activity(*network, panorama, i));
        CHECK(network->place_cells.activity_of(i, panorama, network->landmarks) == raw[i]);
        partial += raw[i] > 0.0F && raw[i] < 0.9F ? 1 : 0;
      }
    }
  }
  CHECK(partial > 4);  // recognitions between the floor and 1, not only all or nothing
}

TEST_CASE("recognising a sweep's landmarks as they arrive gives the PC^R of recognising the whole panorama") {
  // The Controller recognises each landmark when its image arrives, in the slot PanoramaBuilder gives it, and a
  // place cell can be recruited (new prototypes) before the sweep completes: the slots must then be topped up.
  auto network = network_of_many_views(kCells - 1);
  Layer spread{};
  Layer whole{};
  for (const float blend : {0.0F, 0.3F, 0.55F}) {
    const Panorama<Capacity> panorama = blended_panorama(1, kManyViews, blend);
    PanoramaBuilder<Capacity::landmarks_per_panorama> builder;
    builder.begin();
    // The panorama's landmarks arrive weakest first, so every arrival moves the ranks of those already kept; they
    // are recognised in batches of one to four, as images bring them.
    SlotViews<4> image;
    for (std::size_t m = panorama.size(); m-- > 0;) {
      const int slot = builder.add(panorama[m]);
      REQUIRE(slot != kNone);
      REQUIRE(image.put(static_cast<std::size_t>(slot), panorama[m].view));
      if (image.size() == 1 + m % 4 || m == 0) {
        network->place_cells.recognise(image, network->landmarks);
        image.clear();
      }
      if (blend == 0.0F && m == panorama.size() / 2) {
        // Mid-sweep, a new place is learned on another panorama: new prototypes the early slots have not seen.
        int index = kNone;
        REQUIRE(network->place_cells.recruit(test::synthetic_panorama<Capacity>(kCells - 1, kManyViews),
                                             network->landmarks, index) == PlaceRecruitment::recruited);
      }
    }
    REQUIRE(builder.landmarks().size() == panorama.size());
    network->place_cells.compute(builder.landmarks(), builder.slots(), network->landmarks, spread);
    network->place_cells.compute(panorama, network->landmarks, whole);
    REQUIRE(network->place_cells.size() == kCells);
    for (std::size_t i = 0; i < kCells; ++i) {
      CHECK(spread[i] == whole[i]);
      CHECK(spread[i] == brute_force_activity(*network, panorama, i));
    }
    CHECK(spread[1] > 0.0F);
  }
}

TEST_CASE("a sweep with fewer landmarks than the last ignores the slots it did not fill") {
  // Slots past this sweep's landmarks still hold the recognitions of the last sweep's: they must not count.
  auto network = network_of_many_views(kCells);
  const Panorama<Capacity> full = blended_panorama(2, kManyViews, 0.0F);
  Panorama<Capacity> half;
  for (std::size_t m = 0; m < full.size() / 2; ++m) half.push_back(blended_panorama(0, kManyViews, 0.2F)[m]);
  Layer spread{};
  const Panorama<Capacity>* const sweeps[] = {&full, &half};
  for (const Panorama<Capacity>* panorama : sweeps) {
    PanoramaBuilder<Capacity::landmarks_per_panorama> builder;
    builder.begin();
    for (const Landmark& landmark : *panorama) {
      SlotViews<1> one;
      REQUIRE(one.put(static_cast<std::size_t>(builder.add(landmark)), landmark.view));
      network->place_cells.recognise(one, network->landmarks);
    }
    network->place_cells.compute(builder.landmarks(), builder.slots(), network->landmarks, spread);
    for (std::size_t i = 0; i < kCells; ++i) CHECK(spread[i] == brute_force_activity(*network, *panorama, i));
  }
  CHECK(spread[2] < 0.5F);  // cell 2's landmarks filled the other half of the slots in the first sweep
  CHECK(spread[0] > 0.0F);
}

TEST_CASE("a slot put twice in one batch is recognised on its later view") {
  // An image's later landmark can displace an earlier one of the same image from a full panorama, taking its slot.
  auto network = network_of_many_views(kCells);
  const Panorama<Capacity> panorama = blended_panorama(0, kManyViews, 0.0F);
  const Panorama<Capacity> other = blended_panorama(1, kManyViews, 0.0F);
  SlotViews<2> image;
  REQUIRE(image.put(0, other[0].view));
  REQUIRE(image.put(1, panorama[1].view));
  REQUIRE(image.put(0, panorama[0].view));
  CHECK(image.size() == 2);
  CHECK(&image.view(0) == &panorama[0].view);
  CHECK_FALSE(image.put(2, panorama[2].view));
  Layer spread{};
  Layer whole{};
  for (std::size_t m = 2; m < panorama.size(); ++m) {
    SlotViews<1> one;
    REQUIRE(one.put(m, panorama[m].view));
    network->place_cells.recognise(one, network->landmarks);
  }
  network->place_cells.recognise(image, network->landmarks);
  PanoramaSlots<Capacity> slots{};
  for (std::size_t m = 0; m < slots.size(); ++m) slots[m] = static_cast<std::uint16_t>(m);
  network->place_cells.compute(panorama, slots, network->landmarks, spread);
  network->place_cells.compute(panorama, network->landmarks, whole);
  for (std::size_t i = 0; i < kCells; ++i) CHECK(spread[i] == whole[i]);
  CHECK(spread[0] == 1.0F);
}

TEST_CASE("a recruitment screened by the last compute learns what comparing with every prototype learns") {
  // Two networks take the same panoramas, one recognising each first and recruiting on its screening, the other
  // recruiting as on a panorama never seen. Near views reuse prototypes, far ones add some, the memory (16) fills,
  // and the second recruitment on one computed panorama also meets the prototypes the first just learned.
  auto screened = network_of_many_views(2);
  auto plain = network_of_many_views(2);
  Layer raw{};
  std::size_t reused = 0;
  for (const float blend : {0.8F, 0.04F, 0.3F}) {
    for (std::size_t c = 0; c < kCells; ++c) {
      const Panorama<Capacity> panorama = blended_panorama(c, kManyViews, blend);
      screened->place_cells.compute(panorama, screened->landmarks, raw);
      for (int again = 0; again < 2; ++again) {
        const std::size_t before = plain->landmarks.size();
        int screened_index = kNone;
        int plain_index = kNone;
        const PlaceRecruitment from_screening =
            screened->place_cells.recruit_on_computed(panorama, screened->landmarks, screened_index);
        REQUIRE(from_screening == plain->place_cells.recruit(panorama, plain->landmarks, plain_index));
        REQUIRE(screened_index == plain_index);
        REQUIRE(screened->landmarks.size() == plain->landmarks.size());
        if (from_screening == PlaceRecruitment::recruited) {
          const auto index = static_cast<std::size_t>(plain_index);
          const auto& expected = plain->place_cells.cell(index);
          const auto& got = screened->place_cells.cell(index);
          CHECK(std::equal(got.begin(), got.end(), expected.begin(), expected.end()));
          reused += plain->landmarks.size() - before < plain->place_cells.cell(index).size() ? 1 : 0;
        }
      }
    }
  }
  INFO("prototypes " << plain->landmarks.size() << ", place cells " << plain->place_cells.size());
  CHECK(plain->landmarks.full());
  CHECK(reused > 0);
  for (std::size_t p = 0; p < plain->landmarks.size(); ++p) {
    CHECK(screened->landmarks.prototype(p).values == plain->landmarks.prototype(p).values);
  }
}
