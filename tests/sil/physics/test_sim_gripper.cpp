// The gripper: three widths from the controller's GripperParameters, 0.1 m/s jaws, holding once closed on an object.
#include <catch2/catch.hpp>

#include "sim/devices/sim_clock.hpp"
#include "sim/devices/sim_gripper.hpp"

using namespace leash;
using namespace leash::sim;

namespace {

constexpr float kStep_s = 0.005F;

void run(SimGripper& gripper, SimClock& clock, float duration_s) {
  for (float t_s = 0.0F; t_s < duration_s - kStep_s / 2.0F; t_s += kStep_s) {
    gripper.step(kStep_s);
    clock.advance(kStep_s);
  }
}

}  // namespace

TEST_CASE("Gripper: starts open, holding nothing") {
  SimClock clock;
  SimGripper gripper(clock);
  const Sample<GripperState> sample = gripper.read();
  CHECK(sample.status == SampleStatus::ok);
  CHECK(sample.value.width_m == 0.10F);
  CHECK_FALSE(sample.value.holding);
}

TEST_CASE("Gripper: closes on a small or big object at 0.1 m/s and holds it") {
  struct Case {
    GripperAction action;
    float width_m;
  };
  const Case c = GENERATE(Case{GripperAction::close_small, 0.03F}, Case{GripperAction::close_big, 0.06F});
  const float travel_s = (0.10F - c.width_m) / 0.1F;
  SimClock clock;
  SimGripper gripper(clock);
  // The command's width is the controller's; where the jaws stop is the object's.
  gripper.command({c.action, 0.0F});

  run(gripper, clock, travel_s - 0.05F);
  CHECK(gripper.read().value.width_m == Approx(c.width_m + 0.005F).margin(1e-4));
  CHECK_FALSE(gripper.read().value.holding);

  run(gripper, clock, 0.05F + kStep_s);
  const Sample<GripperState> sample = gripper.read();
  CHECK(sample.value.width_m == c.width_m);
  CHECK(sample.value.holding);
  CHECK(sample.stamp_s == clock.now_s());
}

TEST_CASE("Gripper: opening lets go at once and reaches the open width") {
  SimClock clock;
  SimGripper gripper(clock);
  gripper.command({GripperAction::close_small, 0.03F});
  run(gripper, clock, 1.0F);
  REQUIRE(gripper.read().value.holding);

  gripper.command({GripperAction::open, 0.10F});
  gripper.step(kStep_s);
  CHECK_FALSE(gripper.read().value.holding);
  run(gripper, clock, 0.7F);
  CHECK(gripper.read().value.width_m == 0.10F);
  CHECK_FALSE(gripper.read().value.holding);
}

TEST_CASE("Gripper: hold_current changes nothing, and closing again on the held object keeps holding it") {
  SimClock clock;
  SimGripper gripper(clock);
  gripper.command({GripperAction::close_big, 0.06F});
  run(gripper, clock, 0.2F);
  const float halfway_m = gripper.read().value.width_m;
  gripper.command({GripperAction::hold_current, 0.0F});
  run(gripper, clock, 0.2F + kStep_s);
  CHECK(halfway_m == Approx(0.08F).margin(1e-4));
  CHECK(gripper.read().value.width_m == 0.06F);
  CHECK(gripper.read().value.holding);
  gripper.command({GripperAction::close_big, 0.06F});
  CHECK(gripper.read().value.holding);
}
