// Navigator::load_network: one call replaces the learned network and forgets what was about the old one, so that
// no PC^R of the old place cells leaks into the new network's competition and no interaction is carried over.
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>

#include "firmware/control/navigator.hpp"
#include "tests/support/small_capacity.hpp"
#include "tests/unit/memory/network_fixture.hpp"

using namespace leash;
using leash::test::SmallCapacity;

TEST_CASE("Loading a network replaces it and forgets the activities and the interaction of the old one") {
  const test::NetworkRecipe old_recipe{6, 12, 2, 1};
  const test::NetworkRecipe new_recipe{3, 12, 1, 7};
  auto old_network = std::make_unique<Network<SmallCapacity>>();
  auto new_network = std::make_unique<Network<SmallCapacity>>();
  test::learn(*old_network, old_recipe);
  test::learn(*new_network, new_recipe);

  auto navigator = std::make_unique<Navigator<SmallCapacity>>();
  navigator->load_network(*old_network);
  // At old place 1, with the teacher's hand on the joystick.
  const Panorama<SmallCapacity> at_old_place = test::synthetic_panorama<SmallCapacity>(1, old_recipe);
  NavigatorInput input;
  input.range_m = 2.0F;
  input.teacher = TeacherTurn{true, 0.5F};
  navigator->step(input, &at_old_place);
  REQUIRE(navigator->state().raw_winner == 1);
  REQUIRE(navigator->state().interaction);

  navigator->load_network(*new_network);
  test::require_same_network(*new_network, navigator->network());
  CHECK_FALSE(navigator->state().interaction);
  const auto& raw = navigator->raw_activities();
  CHECK(std::all_of(raw.begin(), raw.end(), [](float activity) { return activity == 0.0F; }));

  // Before its first panorama the new network knows no place: the old PC^R of cell 1 would have named it.
  input.time_s = 0.05;
  input.teacher = {};
  navigator->step(input, nullptr);
  CHECK(navigator->state().raw_winner == kNone);

  // Its first panorama is taken whole (panorama_weight applies from the second on).
  const Panorama<SmallCapacity> at_new_place = test::synthetic_panorama<SmallCapacity>(1, new_recipe);
  input.time_s = 0.1;
  navigator->step(input, &at_new_place);
  CHECK(navigator->state().raw_winner == 1);
  CHECK(navigator->raw_activities()[1] == navigator->recognition()[1]);
  CHECK(navigator->raw_activities()[1] > 0.9F);
}
