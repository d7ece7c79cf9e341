#pragma once
// Networks with real content, learned through the model's own paths (PlaceCells::recruit, ContextLayer::update,
// InhibitionLayer::update, ContextualVigilance::learn): for the memory tests and for the benchmark at full
// capacity.

#include <cstddef>
#include <cstdint>

#include "firmware/common/angles.hpp"
#include "firmware/model/network.hpp"
#include "tests/support/synthetic_view.hpp"

namespace leash::test {

/// What to learn; different seeds give networks that differ in every field.
struct NetworkRecipe {
  std::size_t place_cells = 0;
  /// Views a panorama's landmarks are drawn from: fewer than place_cells x landmarks_per_place makes cells
  /// share prototypes, as on a robot that sees one landmark from several places.
  std::size_t distinct_views = 0;
  std::size_t contexts = 0;
  std::uint32_t seed = 1;
};

/// The panorama cell `cell` is recruited on: `landmarks` of them (as many as a place cell stores, by default).
template <class Capacity>
Panorama<Capacity> synthetic_panorama(std::size_t cell, const NetworkRecipe& recipe,
                                      std::size_t landmarks = Capacity::landmarks_per_place) {
  Panorama<Capacity> panorama;
  for (std::size_t m = 0; m < landmarks; ++m) {
    const std::size_t view = (cell * Capacity::landmarks_per_place + m) % recipe.distinct_views;
    const auto azimuth_step = static_cast<float>((cell * 37 + m * 53 + recipe.seed) % 72);
    panorama.push_back({synthetic_view(recipe.seed * 100003U + static_cast<std::uint32_t>(view)),
                        azimuth_step * kAzimuthNeuronWidth_rad, 1.0F});
  }
  return panorama;
}

/// Learns `recipe` into `network` through the model's own recruitment paths; false when a recruitment is refused
/// (the recipe does not fit the capacity). Couple c's home context is c mod (contexts + 1), none for the last
/// residue, so both kinds are present whenever there are contexts.
template <class Capacity>
bool learn_synthetic(Network<Capacity>& network, const NetworkRecipe& recipe) {
  for (std::size_t c = 0; c < recipe.place_cells; ++c) {
    int index = kNone;
    if (network.place_cells.recruit(synthetic_panorama<Capacity>(c, recipe), network.landmarks, index) !=
        PlaceRecruitment::recruited) {
      return false;
    }
  }
  using Contexts = ContextLayer<Capacity>;
  for (std::size_t j = 0; j < recipe.contexts; ++j) {
    // (raw winner, obstacle, gripper) is distinct for every j, so each update recruits a context.
    typename Contexts::Input input{};
    const std::size_t situation = j + recipe.seed;
    Contexts::encode(static_cast<int>(situation % recipe.place_cells), (situation / recipe.place_cells) % 2 == 1,
                     static_cast<GripperWidthClass>((situation / (2 * recipe.place_cells)) % 3), input);
    if (!network.contexts.update(input, input, true).recruited) return false;

    typename InhibitionLayer<Capacity>::Layer wrong{};
    wrong[j % recipe.place_cells] = 1.0F;
    wrong[(j + 1) % recipe.place_cells] = 0.5F;  // a partial inhibition: weight 0.25, not just 0 and 1
    const auto gripper = static_cast<GripperWidthClass>((j + recipe.seed) % 3);
    network.inhibition.update(wrong, static_cast<int>(j), true, gripper);
    network.vigilance.learn(static_cast<int>(j), true, 0.3F + 0.05F * static_cast<float>(j + recipe.seed));
  }
  for (std::size_t c = 0; c < recipe.place_cells; ++c) {
    const float heading_rad = wrap_to_two_pi(0.7F * static_cast<float>(c) + 0.1F * static_cast<float>(recipe.seed));
    const std::size_t home = c % (recipe.contexts + 1);
    network.couples.add(c, heading_rad, home == recipe.contexts ? kNone : static_cast<int>(home), true);
    network.couples.follow_heading(heading_rad, true);
  }
  return true;
}

}  // namespace leash::test
