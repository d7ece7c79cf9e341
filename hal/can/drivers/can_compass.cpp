#include "hal/can/drivers/can_compass.hpp"

namespace leash::hal::can {

SampleStatus CompassJudge::operator()(const io_node::Compass& message, float& heading_rad) const noexcept {
  heading_rad = message.heading_rad;
  return to_sample_status(message.status);
}

}  // namespace leash::hal::can
