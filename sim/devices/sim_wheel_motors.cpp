#include "sim/devices/sim_wheel_motors.hpp"

#include <cmath>

namespace leash::sim {

void SimWheelMotors::command(float left_radps, float right_radps) noexcept {
  if (!std::isfinite(left_radps) || !std::isfinite(right_radps)) {
    ++dropped_commands_;
    return;
  }
  body_.command_wheels(left_radps, right_radps);
}

void SimWheelMotors::stop() noexcept {
  // The motors' own lag still applies: a stop brakes as fast as the motors can, not instantly.
  ++stops_;
  body_.command_wheels(0.0F, 0.0F);
}

Sample<WheelState> SimWheelMotors::read() noexcept { return {body_.wheels(), clock_.now_s(), SampleStatus::ok}; }

}  // namespace leash::sim
