// The pan servo: finite speed (the commanded one, at most 6 rad/s), travel limited to +/- 170 degrees.
#include <catch2/catch.hpp>

#include <limits>

#include "sim/devices/sim_clock.hpp"
#include "sim/devices/sim_pan_servo.hpp"

using namespace leash;
using namespace leash::sim;

namespace {

constexpr float kStep_s = 0.005F;
constexpr float kHalfPi = 1.5707964F;

/// Sim time from the command until the servo reports it has settled.
double time_to_settle(SimPanServo& servo, SimClock& clock) {
  const double start_s = clock.now_s();
  while (servo.read().value.moving && clock.now_s() - start_s < 10.0) {
    servo.step(kStep_s);
    clock.advance(kStep_s);
  }
  return clock.now_s() - start_s;
}

}  // namespace

TEST_CASE("Pan servo: travels 90 degrees in (90 degrees - tolerance) / speed") {
  struct Case {
    float commanded_radps;
    float expected_radps;
  };
  const Case c = GENERATE(Case{2.0F, 2.0F}, Case{6.0F, 6.0F}, Case{50.0F, 6.0F});
  SimClock clock;
  SimPanServo servo(clock);
  CHECK_FALSE(servo.read().value.moving);
  servo.command(kHalfPi, c.commanded_radps);
  CHECK(servo.read().value.moving);
  // "Moving" ends within the settled tolerance of 0.005 rad; the step is 5 ms.
  CHECK(time_to_settle(servo, clock) == Approx((kHalfPi - 0.005F) / c.expected_radps).margin(kStep_s));
  servo.step(kStep_s);
  const Sample<PanServoState> sample = servo.read();
  CHECK(sample.status == SampleStatus::ok);
  CHECK(sample.stamp_s == clock.now_s());
  CHECK(sample.value.angle_rad == kHalfPi);
}

TEST_CASE("Pan servo: travels back the other way as fast") {
  SimClock clock;
  SimPanServo servo(clock);
  servo.command(kHalfPi, 6.0F);
  time_to_settle(servo, clock);
  servo.command(-kHalfPi, 6.0F);
  CHECK(time_to_settle(servo, clock) == Approx((2.0F * kHalfPi - 0.005F) / 6.0F).margin(kStep_s));
}

TEST_CASE("Pan servo: targets beyond +/- 170 degrees stop at the end stop") {
  const float sign = GENERATE(1.0F, -1.0F);
  SimClock clock;
  SimPanServo servo(clock);
  servo.command(sign * 3.1F, 6.0F);
  time_to_settle(servo, clock);
  servo.step(kStep_s);
  CHECK(servo.read().value.angle_rad == Approx(sign * 170.0F * 0.017453292F).margin(1e-6));
}

TEST_CASE("Pan servo: a command it cannot deliver is dropped and counted") {
  SimClock clock;
  SimPanServo servo(clock);
  servo.command(1.0F, 0.0F);
  servo.command(1.0F, -2.0F);
  servo.command(std::numeric_limits<float>::quiet_NaN(), 2.0F);
  servo.command(1.0F, std::numeric_limits<float>::infinity());
  servo.step(kStep_s);
  CHECK(servo.dropped_commands() == 4);
  CHECK(servo.read().value.angle_rad == 0.0F);
  CHECK_FALSE(servo.read().value.moving);
}
