#include "sim/devices/sim_pan_servo.hpp"

#include <algorithm>
#include <cmath>

#include "sim/devices/move_toward.hpp"

namespace leash::sim {

SimPanServo::SimPanServo(const hal::Clock& clock, const SimPanServoParameters& parameters)
    : clock_(clock), parameters_(parameters) {}

void SimPanServo::command(float angle_rad, float speed_radps) noexcept {
  if (!std::isfinite(angle_rad) || !std::isfinite(speed_radps) || speed_radps <= 0.0F) {
    ++dropped_commands_;
    return;
  }
  target_rad_ = std::clamp(angle_rad, -parameters_.travel_limit_rad, parameters_.travel_limit_rad);
  speed_radps_ = std::min(speed_radps, parameters_.max_speed_radps);
}

void SimPanServo::step(float dt_s) noexcept {
  angle_rad_ = move_toward(angle_rad_, target_rad_, speed_radps_ * dt_s);
}

Sample<PanServoState> SimPanServo::read() noexcept {
  const bool moving = std::fabs(target_rad_ - angle_rad_) > parameters_.settled_tolerance_rad;
  return {PanServoState{angle_rad_, moving}, clock_.now_s(), SampleStatus::ok};
}

}  // namespace leash::sim
