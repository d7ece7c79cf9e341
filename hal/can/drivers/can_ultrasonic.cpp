#include "hal/can/drivers/can_ultrasonic.hpp"

namespace leash::hal::can {

SampleStatus UltrasonicJudge::operator()(const io_node::Ultrasonic& message, float& range_m) const noexcept {
  range_m = message.range_m;
  const SampleStatus status = to_sample_status(message.status);
  return status == SampleStatus::ok && range_m < min_range_m ? SampleStatus::out_of_range : status;
}

}  // namespace leash::hal::can
