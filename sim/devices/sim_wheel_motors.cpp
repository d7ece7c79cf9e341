#include "sim/devices/sim_wheel_motors.hpp"

#include <cmath>

#include "sim/world/gaussian_noise.hpp"

namespace leash::sim {

SimWheelMotors::SimWheelMotors(RobotBody& body, const hal::Clock& clock, std::uint64_t seed,
                               const SimWheelMotorsParameters& parameters)
    : body_(body), clock_(clock) {
  GaussianNoise noise(seed);
  for (float& scale : encoder_scales_) scale = 1.0F + parameters.odometry_scale_sigma * static_cast<float>(noise.next());
}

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

Sample<WheelState> SimWheelMotors::read() noexcept {
  WheelState encoders = body_.wheels();
  for (std::size_t side = 0; side < encoder_scales_.size(); ++side) {
    encoders.position_rad[side] *= encoder_scales_[side];
    encoders.velocity_radps[side] *= encoder_scales_[side];
  }
  return {encoders, clock_.now_s(), SampleStatus::ok};
}

}  // namespace leash::sim
