#include "hal/can/drivers/can_pan_servo.hpp"

#include <cmath>

namespace leash::hal::can {

SampleStatus PanServoJudge::operator()(const io_node::PanStatus& message, PanServoState& state) const noexcept {
  state = {message.angle_rad, message.moving};
  const SampleStatus status = to_sample_status(message.status);
  return status == SampleStatus::ok && std::fabs(state.angle_rad) > max_angle_rad ? SampleStatus::out_of_range
                                                                                   : status;
}

}  // namespace leash::hal::can
