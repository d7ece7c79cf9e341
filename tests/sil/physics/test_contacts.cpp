// Walls and blocks stop the body: driving into them at full speed for 10 s, the robot's axis never comes closer to
// a surface than its radius minus 1 cm, while its wheels keep turning (they slip, as real wheels do). The body is
// frictionless, so met off-centre or at an angle it slides along the surface.
#include <catch2/catch.hpp>

#include <algorithm>

#include "firmware/common/angles.hpp"
#include "tests/sil/physics/sim_rig.hpp"
#include "tests/sil/physics/test_worlds.hpp"

using namespace leash;
using namespace leash::sim;
using namespace leash::sim::test;

namespace {

/// The robot body's radius, from its documented default.
const float kRadius_m = RobotBodyParameters{}.body_radius_m;
constexpr float kAllowedPenetration_m = 0.01F;
constexpr float kPush_s = 10.0F;

struct PushResult {
  float closest_m = 1e9F;  ///< the smallest clearance seen over the run
  float heading_change_rad = 0.0F;
  float encoder_travel_rad = 0.0F;
};

/// Drives at full speed, both wheels, for 10 s.
PushResult push_into(const WorldDescription& world) {
  SimRig rig(world);
  PushResult result;
  rig.wheels.command(12.0F, 12.0F);
  rig.run_for(kPush_s, [&] { result.closest_m = std::min(result.closest_m, clearance_m(world, rig.robot().pose())); });
  result.heading_change_rad = circular_distance(rig.robot().pose().heading_rad, world.start.heading_rad);
  result.encoder_travel_rad = rig.robot().wheels().position_rad[0];
  return result;
}

void check_held_off(const PushResult& result) {
  CHECK(result.closest_m >= kRadius_m - kAllowedPenetration_m);
  // It did reach the surface: a run that never touched proves nothing.
  CHECK(result.closest_m < kRadius_m + 0.005F);
  // Contacts on a frictionless round body act through its axis: they push it, they do not turn it.
  CHECK(result.heading_change_rad < 1e-5F);
  // 10 s at 12 rad/s, less the motor lag's start (tau * 12 rad/s), to within one step's turn: the wheels never
  // stopped.
  CHECK(result.encoder_travel_rad == Approx(12.0F * (kPush_s - 0.05F)).margin(12.0F * kPhysicsStep_s));
}

}  // namespace

TEST_CASE("Contacts: a wall stops the robot head-on") {
  check_held_off(push_into(room(6.0F, 6.0F, {5.0F, 3.0F, 0.0F})));
}

TEST_CASE("Contacts: a wall met at an angle holds the robot off while it slides along") {
  check_held_off(push_into(room(6.0F, 6.0F, {4.0F, 2.0F, 0.5F})));
}

TEST_CASE("Contacts: a block stops the robot head-on") {
  check_held_off(push_into(room(6.0F, 6.0F, {1.0F, 3.0F, 0.0F}, {square_block("P", 3.0F, 3.0F, 0.4F)})));
}

TEST_CASE("Contacts: a block turned 45 degrees holds the robot off its corner, met head-on or off-centre") {
  const float offset_m = GENERATE(0.0F, 0.05F, 0.15F);
  check_held_off(
      push_into(room(6.0F, 6.0F, {1.0F, 3.0F + offset_m, 0.0F}, {square_block("P", 3.0F, 3.0F, 0.4F, 0.7853982F)})));
}

TEST_CASE("Contacts: each time the body meets a surface counts one collision, however long it stays") {
  SimRig rig(room(6.0F, 6.0F, {5.0F, 3.0F, 0.0F}, {square_block("P", 3.0F, 3.0F, 0.4F)}));
  // Standing 0.88 m from the east wall and 1.8 m from the block's face: no contact.
  rig.run_for(1.0F);
  CHECK(rig.physics.collisions() == 0);
  CHECK_FALSE(rig.physics.in_contact());
  // Into the east wall, and held against it for 3 s: one collision.
  rig.wheels.command(12.0F, 12.0F);
  rig.run_for(3.0F);
  CHECK(rig.physics.collisions() == 1);
  CHECK(rig.physics.in_contact());
  // Backing off 0.4 m, then into the wall again: a second one.
  rig.wheels.command(-12.0F, -12.0F);
  rig.run_for(1.0F);
  CHECK_FALSE(rig.physics.in_contact());
  CHECK(rig.physics.collisions() == 1);
  rig.wheels.command(12.0F, 12.0F);
  rig.run_for(2.0F);
  CHECK(rig.physics.collisions() == 2);
  // Backing into the block, whose east face is 2.56 m behind the body at the wall (8 s at 0.42 m/s is 3.4 m):
  // a third, on a block this time.
  rig.wheels.command(-12.0F, -12.0F);
  rig.run_for(8.0F);
  CHECK(rig.physics.collisions() == 3);
  CHECK(clearance_m(rig.physics.scene().world(), rig.robot().pose()) < RobotBodyParameters{}.body_radius_m + 0.005F);
}
