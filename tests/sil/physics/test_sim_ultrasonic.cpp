// The ultrasonic cone against walls and blocks at known distances, measured from the front of the body
// (body radius 0.12 m ahead of its axis).
#include <catch2/catch.hpp>

#include <cmath>

#include "tests/sil/physics/sim_rig.hpp"
#include "tests/sil/physics/test_worlds.hpp"

using namespace leash;
using namespace leash::sim;
using namespace leash::sim::test;

namespace {
/// The robot body's radius, from its documented default.
const float kRadius_m = RobotBodyParameters{}.body_radius_m;
constexpr float kTolerance_m = 0.01F;
constexpr float kHalfPi = 1.5707964F;
constexpr float kDegree_rad = 0.017453292F;
}  // namespace

TEST_CASE("Ultrasonic: range to a wall straight ahead") {
  struct Case {
    RobotStart start;
    float expected_m;
  };
  const Case c = GENERATE(Case{{3.0F, 3.0F, 0.0F}, 6.0F - 3.0F - kRadius_m},        // east wall
                          Case{{2.0F, 2.5F, kHalfPi}, 6.0F - 2.5F - kRadius_m},     // north wall
                          Case{{1.3F, 4.0F, 2.0F * kHalfPi}, 1.3F - kRadius_m},     // west wall
                          Case{{4.0F, 0.5F, 3.0F * kHalfPi}, 0.5F - kRadius_m});    // south wall
  SimRig rig(room(6.0F, 6.0F, c.start));
  const Sample<float> range = rig.ultrasonic.read();
  CHECK(range.status == SampleStatus::ok);
  CHECK(range.value == Approx(c.expected_m).margin(kTolerance_m));
}

TEST_CASE("Ultrasonic: range to a wall met at an angle is the nearest ray of the cone") {
  // Facing the east wall 10 degrees off its normal, the cone's ray at -10 degrees runs along the normal: the
  // nearest echo is the perpendicular distance from the sensor.
  SimRig rig(room(6.0F, 6.0F, {3.0F, 3.0F, 10.0F * kDegree_rad}));
  const float sensor_x_m = 3.0F + kRadius_m * std::cos(10.0F * kDegree_rad);
  CHECK(rig.ultrasonic.read().value == Approx(6.0F - sensor_x_m).margin(kTolerance_m));
}

TEST_CASE("Ultrasonic: range to a block ahead") {
  // Block face at 2.5 - 0.15 = 2.35 m, sensor at 1.0 + 0.12 m.
  SimRig rig(room(6.0F, 6.0F, {1.0F, 3.0F, 0.0F}, {square_block("A", 2.5F, 3.0F, 0.3F)}));
  const Sample<float> range = rig.ultrasonic.read();
  CHECK(range.status == SampleStatus::ok);
  CHECK(range.value == Approx(2.35F - 1.12F).margin(kTolerance_m));
}

TEST_CASE("Ultrasonic: the cone sees a block 12 degrees off the axis and misses one at 25 degrees") {
  // A 0.2 m block 1.5 m from the sensor spans about +/- 3.8 degrees around its bearing.
  constexpr RobotStart kStart{2.0F, 3.0F, 0.0F};
  const float sensor_x_m = kStart.x_m + kRadius_m;
  auto block_at = [&](float bearing_rad) {
    return square_block("B", sensor_x_m + 1.5F * std::cos(bearing_rad), 3.0F + 1.5F * std::sin(bearing_rad), 0.2F);
  };
  SimRig seen(room(6.0F, 6.0F, kStart, {block_at(12.0F * kDegree_rad)}));
  CHECK(seen.ultrasonic.read().value == Approx(1.5F - 0.1F).margin(0.05F));
  SimRig missed(room(6.0F, 6.0F, kStart, {block_at(25.0F * kDegree_rad)}));
  CHECK(missed.ultrasonic.read().value == Approx(6.0F - sensor_x_m).margin(kTolerance_m));  // the wall behind
}

TEST_CASE("Ultrasonic: nothing within the maximum range reads ok at the maximum") {
  SimRig rig(room(12.0F, 12.0F, {6.0F, 6.0F, 0.3F}));
  const Sample<float> range = rig.ultrasonic.read();
  CHECK(range.status == SampleStatus::ok);
  CHECK(range.value == 4.0F);
}

TEST_CASE("Ultrasonic: pressed against a wall reads out of range, keeping the last good value and its stamp") {
  SimRig rig(room(6.0F, 6.0F, {5.0F, 3.0F, 0.0F}));
  rig.wheels.command(6.0F, 6.0F);
  Sample<float> last_ok;
  Sample<float> range = rig.ultrasonic.read();
  while (range.ok() && rig.clock.now_s() < 10.0) {
    last_ok = range;
    rig.step();
    range = rig.ultrasonic.read();
  }
  CHECK(range.status == SampleStatus::out_of_range);
  CHECK(range.value == last_ok.value);
  CHECK(range.stamp_s == last_ok.stamp_s);
  CHECK(last_ok.value >= 0.02F);
  CHECK(last_ok.value < 0.03F);  // 1 mm per step at this speed: the last ok reading was just above the minimum
}

TEST_CASE("Ultrasonic: a block taken out of the room is not heard, and is again once put back") {
  // The sensor at 2.5 + 0.12 m; the block's face at 3.5 - 0.15 m; behind it, the east wall at 6 m.
  SimRig rig(room(6.0F, 6.0F, {2.5F, 3.0F, 0.0F}, {square_block("O", 3.5F, 3.0F, 0.3F)}));
  CHECK(rig.ultrasonic.read().value == Approx(3.35F - 2.62F).margin(kTolerance_m));
  rig.physics.scene().set_block_present(0, false);
  CHECK_FALSE(rig.physics.scene().block_present(0));
  CHECK(rig.ultrasonic.read().value == Approx(6.0F - 2.62F).margin(kTolerance_m));
  rig.physics.scene().set_block_present(0, false);  // already out: nothing changes
  rig.physics.scene().set_block_present(0, true);
  CHECK(rig.ultrasonic.read().value == Approx(3.35F - 2.62F).margin(kTolerance_m));
}
