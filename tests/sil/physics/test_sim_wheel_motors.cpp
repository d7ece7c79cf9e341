// The wheel motors device: commands reach the body, stop() brakes, encoders read as the body's wheels turn, each
// times its seeded scale.
#include <catch2/catch.hpp>

#include <limits>

#include "tests/sil/physics/sim_rig.hpp"
#include "tests/sil/physics/test_worlds.hpp"

using namespace leash;
using namespace leash::sim;
using namespace leash::sim::test;

TEST_CASE("Wheel motors: encoders integrate the wheel speeds and are stamped with sim time") {
  SimRig rig(room(10.0F, 10.0F, {2.0F, 5.0F, 0.0F}));
  rig.wheels.command(6.0F, 6.0F);
  rig.run_for(2.0F);
  const Sample<WheelState> sample = rig.wheels.read();
  CHECK(sample.status == SampleStatus::ok);
  CHECK(sample.stamp_s == rig.clock.now_s());
  CHECK(sample.stamp_s == Approx(2.0).margin(1e-6));
  CHECK(sample.value.velocity_radps[0] == Approx(6.0F).epsilon(1e-3));
  // 2 s at 6 rad/s, less what the motor lag took at the start (tau * 6 rad/s), to within one step's turn.
  CHECK(sample.value.position_rad[0] == Approx(6.0F * (2.0F - 0.05F)).margin(6.0F * kPhysicsStep_s));
  CHECK(sample.value.position_rad[1] == sample.value.position_rad[0]);
}

TEST_CASE("Wheel motors: stop() brings the wheels and the body to rest") {
  SimRig rig(room(10.0F, 10.0F, {2.0F, 5.0F, 0.0F}));
  rig.wheels.command(8.0F, 4.0F);
  rig.run_for(1.0F);
  rig.wheels.stop();
  rig.run_for(1.0F);
  const Pose2D before = rig.robot().pose();
  rig.run_for(1.0F);
  const Pose2D after = rig.robot().pose();
  CHECK(rig.wheels.stops() == 1);
  CHECK(std::abs(rig.wheels.read().value.velocity_radps[0]) < 1e-3F);
  CHECK(std::abs(after.x_m - before.x_m) < 1e-4F);
  CHECK(std::abs(after.y_m - before.y_m) < 1e-4F);
}

TEST_CASE("Wheel motors: a command that is not finite is dropped and counted") {
  SimRig rig(room(10.0F, 10.0F, {2.0F, 5.0F, 0.0F}));
  rig.wheels.command(5.0F, 5.0F);
  rig.wheels.command(std::numeric_limits<float>::quiet_NaN(), 1.0F);
  rig.run_for(0.5F);
  CHECK(rig.wheels.dropped_commands() == 1);
  CHECK(rig.wheels.read().value.velocity_radps[0] == Approx(5.0F).epsilon(1e-3));
}

TEST_CASE("Wheel motors: each encoder reads its wheel's turn times a scale drawn from the seed") {
  SimRig rig(room(10.0F, 10.0F, {2.0F, 5.0F, 0.0F}));
  const SimWheelMotorsParameters parameters{.odometry_scale_sigma = 0.02F};
  SimWheelMotors scaled(rig.physics.robot(), rig.clock, 42, parameters);
  const SimWheelMotors same_seed(rig.physics.robot(), rig.clock, 42, parameters);
  const SimWheelMotors other_seed(rig.physics.robot(), rig.clock, 43, parameters);
  CHECK(scaled.encoder_scales() == same_seed.encoder_scales());
  CHECK(scaled.encoder_scales() != other_seed.encoder_scales());
  for (const float scale : scaled.encoder_scales()) {
    CHECK(scale != 1.0F);
    CHECK(std::abs(scale - 1.0F) < 0.1F);  // five sigmas
  }

  rig.wheels.command(6.0F, 4.0F);
  rig.run_for(1.0F);
  const WheelState truth = rig.wheels.read().value;
  const WheelState read = scaled.read().value;
  for (std::size_t side = 0; side < 2; ++side) {
    CHECK(read.velocity_radps[side] == Approx(truth.velocity_radps[side] * scaled.encoder_scales()[side]));
    CHECK(read.position_rad[side] == Approx(truth.position_rad[side] * scaled.encoder_scales()[side]));
  }
}
