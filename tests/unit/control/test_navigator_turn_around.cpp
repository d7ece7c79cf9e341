// The navigator's turn-around (HeadingControlParameters::full_rate_turn_around, on by default): on, a robot whose
// winning couple points more than a quarter turn away turns on the spot, at the clip even where the sin law would
// nearly stop, and keeps driving when the couple is ahead.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "firmware/control/navigator.hpp"
#include "tests/support/small_capacity.hpp"
#include "tests/support/synthetic_network.hpp"

using namespace leash;
using leash::test::SmallCapacity;

namespace {

constexpr float kHeading_rad = 1.0F;
const test::NetworkRecipe kRecipe{.place_cells = 1, .distinct_views = 8, .contexts = 0, .seed = 5};

/// The motion of the first steps of a navigator that knows one place, whose one couple points `couple_rad`, for a
/// robot heading kHeading_rad with nothing ahead.
struct Walk {
  Walk(float couple_rad, const NavigatorParameters& parameters)
      : navigator(std::make_unique<Navigator<SmallCapacity>>(parameters)) {
    auto network = std::make_unique<Network<SmallCapacity>>(parameters.network);
    int index = kNone;
    const Panorama<SmallCapacity> view = test::synthetic_panorama<SmallCapacity>(0, kRecipe);
    REQUIRE(network->place_cells.recruit(view, network->landmarks, index) == PlaceRecruitment::recruited);
    network->couples.add(0, couple_rad, kNone, false);
    navigator->load_network(*network);
    NavigatorInput input;
    input.heading_rad = kHeading_rad;
    input.range_m = 5.0F;
    first = navigator->step(input, &view);
    REQUIRE(navigator->state().competition.winner == 0);
    input.time_s = 0.05;
    second = navigator->step(input, nullptr);
  }
  std::unique_ptr<Navigator<SmallCapacity>> navigator;
  Motion first;
  Motion second;
};

}  // namespace

TEST_CASE("a couple nearly behind: the robot turns on the spot at the clip, on the error's side") {
  const NavigatorParameters parameters;
  REQUIRE(parameters.heading.full_rate_turn_around);
  const HeadingControlParameters& heading = parameters.heading;
  for (const float side : {1.0F, -1.0F}) {
    const Walk walk(kHeading_rad + side * (kPi - 0.1F), parameters);
    CHECK(walk.first.forward_mps == 0.0F);
    CHECK(walk.first.turn_radps == Approx(side * heading.max_turn_rate_radps));
    CHECK(walk.second.turn_radps == Approx(side * heading.max_turn_rate_radps));
  }
}

TEST_CASE("a couple ahead: the robot drives on at cruise speed, turning by the sin law") {
  const NavigatorParameters parameters;
  const Walk walk(kHeading_rad + 0.2F, parameters);
  CHECK(walk.first.forward_mps == Approx(parameters.heading.cruise_speed_mps));
  CHECK(walk.first.turn_radps == Approx(parameters.heading.turn_gain_radps * std::sin(0.2F)));
}

TEST_CASE("turn-around off: the sin law's slow turn, driving on") {
  NavigatorParameters parameters;
  parameters.heading.full_rate_turn_around = false;
  const Walk walk(kHeading_rad + kPi - 0.1F, parameters);
  CHECK(walk.first.forward_mps == Approx(parameters.heading.cruise_speed_mps));
  CHECK(walk.first.turn_radps == Approx(parameters.heading.turn_gain_radps * std::sin(0.1F)).epsilon(1e-3));
}
