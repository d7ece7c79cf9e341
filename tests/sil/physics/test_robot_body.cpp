// The differential drive on the Bullet body: wheel speeds give the body speeds of the kinematics
// (v = r (wl + wr) / 2, omega = r (wr - wl) / track) once the first-order motor lag has settled.
#include <catch2/catch.hpp>

#include <cmath>

#include "firmware/common/angles.hpp"
#include "tests/sil/physics/sim_rig.hpp"
#include "tests/sil/physics/test_worlds.hpp"

using namespace leash;
using namespace leash::sim;
using namespace leash::sim::test;

namespace {
constexpr float kWheelRadius_m = 0.035F;
constexpr float kTrack_m = 0.20F;
constexpr float kSettle_s = 0.5F;  // ten motor time constants: the lag is down to e^-10
}  // namespace

TEST_CASE("Robot body: the defaults match the controller's drive geometry") {
  const RobotBodyParameters parameters;
  CHECK(parameters.drive.wheel_radius_m == kWheelRadius_m);
  CHECK(parameters.drive.track_width_m == kTrack_m);
  CHECK(parameters.drive.max_wheel_speed_radps == 12.0F);
  CHECK(parameters.body_radius_m == 0.12F);
}

TEST_CASE("Robot body: starts at the world's start pose") {
  SimRig rig(room(6.0F, 6.0F, {1.5F, 2.5F, 4.0F}));
  const Pose2D pose = rig.robot().pose();
  CHECK(pose.x_m == Approx(1.5F).margin(1e-6));
  CHECK(pose.y_m == Approx(2.5F).margin(1e-6));
  CHECK(pose.heading_rad == Approx(4.0F).margin(1e-5));
}

TEST_CASE("Robot body: equal wheel speeds drive straight at r * w") {
  const float heading_rad = GENERATE(0.0F, 0.7F, 3.0F);
  const float wheel_radps = GENERATE(4.0F, 8.0F, 12.0F);
  SimRig rig(room(10.0F, 10.0F, {5.0F, 5.0F, heading_rad}));
  rig.wheels.command(wheel_radps, wheel_radps);
  rig.run_for(kSettle_s);

  const Pose2D before = rig.robot().pose();
  constexpr float kMeasure_s = 2.0F;
  rig.run_for(kMeasure_s);
  const Pose2D after = rig.robot().pose();

  const float expected_mps = kWheelRadius_m * wheel_radps;
  const float speed_mps = std::hypot(after.x_m - before.x_m, after.y_m - before.y_m) / kMeasure_s;
  CHECK(speed_mps == Approx(expected_mps).epsilon(0.05));
  // Along the heading, which does not drift.
  CHECK(std::atan2(after.y_m - before.y_m, after.x_m - before.x_m) == Approx(wrap_to_pi(heading_rad)).margin(1e-3));
  CHECK(circular_distance(after.heading_rad, heading_rad) < 1e-4F);
}

TEST_CASE("Robot body: opposite wheel speeds turn in place at r (wr - wl) / track") {
  const float wheel_radps = GENERATE(-10.0F, -3.0F, 3.0F, 10.0F);
  SimRig rig(room(6.0F, 6.0F, {3.0F, 3.0F, 1.0F}));
  rig.wheels.command(-wheel_radps, wheel_radps);
  rig.run_for(kSettle_s);

  const Pose2D start = rig.robot().pose();
  float turned_rad = 0.0F;
  float previous_rad = start.heading_rad;
  constexpr float kMeasure_s = 1.0F;
  rig.run_for(kMeasure_s, [&] {
    const float heading_rad = rig.robot().pose().heading_rad;
    turned_rad += wrap_to_pi(heading_rad - previous_rad);
    previous_rad = heading_rad;
  });

  const float expected_radps = kWheelRadius_m * 2.0F * wheel_radps / kTrack_m;
  CHECK(turned_rad / kMeasure_s == Approx(expected_radps).epsilon(0.05));
  const Pose2D end = rig.robot().pose();
  CHECK(std::hypot(end.x_m - start.x_m, end.y_m - start.y_m) < 1e-3F);
}

TEST_CASE("Robot body: wheel speeds follow the command with the motor time constant") {
  SimRig rig(room(10.0F, 10.0F, {5.0F, 5.0F, 0.0F}));
  rig.wheels.command(10.0F, -5.0F);
  rig.run_for(0.05F);  // one time constant: 1 - 1/e of the way
  const WheelState wheels = rig.robot().wheels();
  CHECK(wheels.velocity_radps[0] == Approx(10.0F * (1.0F - std::exp(-1.0F))).epsilon(1e-3));
  CHECK(wheels.velocity_radps[1] == Approx(-5.0F * (1.0F - std::exp(-1.0F))).epsilon(1e-3));
}

TEST_CASE("Robot body: wheel speeds saturate at the maximum") {
  SimRig rig(room(10.0F, 10.0F, {5.0F, 5.0F, 0.0F}));
  rig.wheels.command(30.0F, -30.0F);
  rig.run_for(kSettle_s);
  CHECK(rig.robot().wheels().velocity_radps[0] == Approx(12.0F).epsilon(1e-3));
  CHECK(rig.robot().wheels().velocity_radps[1] == Approx(-12.0F).epsilon(1e-3));
}
