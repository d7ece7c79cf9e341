// Couples: the orientation the robot steers toward, the winner's or the mean of the couples near it
// (Couples::steering_orientation).
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include "firmware/model/couples.hpp"
#include "tests/support/small_capacity.hpp"

using namespace leash;
using Capacity = leash::test::SmallCapacity;
using Layer = Couples<Capacity>::Layer;

namespace {

/// Three couples: PC^R 0.60, 0.55 and 0.30, orientations 0, pi/2 and pi.
struct ThreeCouples {
  ThreeCouples() {
    couples.add(0, 0.0F, kNone, false);
    couples.add(1, 1.5707964F, kNone, false);
    couples.add(2, 3.1415927F, kNone, false);
    raw[0] = 0.60F;
    raw[1] = 0.55F;
    raw[2] = 0.30F;
  }
  Competition compete() { return couples.compete(raw, inhibition, 3, kNone, biased); }
  Couples<Capacity> couples;
  Layer raw{};
  Layer inhibition{};
  Layer biased{};
};

}  // namespace

TEST_CASE("With no margin the robot steers by the winner's orientation, as the paper") {
  ThreeCouples three;
  const Competition competition = three.compete();
  REQUIRE(competition.winner == 0);
  CHECK(three.couples.steering_orientation(three.biased, 3, competition, 0.0F, kPi) == 0.0F);
}

TEST_CASE("Within the margin the couples' orientations are averaged, each weighted by its lead over the floor") {
  ThreeCouples three;
  const Competition competition = three.compete();
  // Margin 0.1: the floor is 0.5, so couple 0 weighs 0.10 and couple 1 0.05; couple 2 (0.30) is out.
  const float steering_rad = three.couples.steering_orientation(three.biased, 3, competition, 0.1F, kPi);
  CHECK(steering_rad == Approx(std::atan2(0.05, 0.10)).margin(1e-5));
  // Margin 0.05: couple 1 sits on the floor and weighs nothing.
  CHECK(three.couples.steering_orientation(three.biased, 3, competition, 0.05F, kPi) == Approx(0.0F).margin(1e-6));
}

TEST_CASE("An inhibited couple adds nothing to the steering") {
  ThreeCouples three;
  three.inhibition[1] = 1.0F;
  const Competition competition = three.compete();
  CHECK(three.couples.steering_orientation(three.biased, 3, competition, 0.1F, kPi) == Approx(0.0F).margin(1e-6));
}

TEST_CASE("Couples in the margin that cancel out leave the winner's orientation") {
  Couples<Capacity> couples;
  couples.add(0, 0.5F, kNone, false);
  couples.add(1, 0.5F + 3.1415927F, kNone, false);
  Layer raw{};
  raw[0] = 0.6F;
  raw[1] = 0.6F;
  Layer inhibition{};
  Layer biased{};
  const Competition competition = couples.compete(raw, inhibition, 2, kNone, biased);
  REQUIRE(competition.winner == 0);
  // In float the two vectors leave a residue pointing anywhere; the winner's orientation is kept instead.
  CHECK(couples.steering_orientation(biased, 2, competition, 0.2F, kPi) == 0.5F);
  // Three couples 120 degrees apart, the winner a little ahead: their mean is short, so the winner's again.
  couples.add(1, 0.5F + 2.0943951F, kNone, false);
  couples.add(2, 0.5F - 2.0943951F, kNone, false);
  raw = {0.62F, 0.6F, 0.6F};
  const Competition three_ways = couples.compete(raw, inhibition, 3, kNone, biased);
  CHECK(couples.steering_orientation(biased, 3, three_ways, 0.2F, kPi) == 0.5F);
}

TEST_CASE("No winner: nothing to steer by but theta_d's default") {
  Couples<Capacity> couples;
  Layer biased{};
  CHECK(couples.steering_orientation(biased, 0, Competition{}, 0.25F, kPi) == 0.0F);
}
