#include "hal/can/drivers/odrive_emergency_stop.hpp"

#include <linux/can/raw.h>
#include <sys/socket.h>
#include <unistd.h>

#include "hal/can/codec/odrive_messages.hpp"

namespace leash::hal::can {

OdriveEmergencyStop::~OdriveEmergencyStop() {
  if (descriptor_ >= 0) close(descriptor_);
}

OpenResult OdriveEmergencyStop::open(const char* interface_name, const CanNodeIds& ids) {
  if (descriptor_ >= 0) return {OpenError::already_open, 0, "the emergency stop is already open"};
  const std::array<std::uint8_t, 2> axes{ids.left_axis, ids.right_axis};
  std::size_t next = 0;
  for (const std::uint8_t axis : axes) {
    const Encoded velocity = odrive::encode(axis, odrive::SetInputVel{});
    const Encoded idle = odrive::encode(axis, odrive::SetAxisState{.requested_state = odrive::AxisState::idle});
    if (!velocity.ok() || !idle.ok()) return {OpenError::option_failed, 0, "the emergency stop's node ids are not valid"};
    frames_[next++] = to_raw_frame(velocity.frame);
    frames_[next++] = to_raw_frame(idle.frame);
  }
  int descriptor = -1;
  if (OpenResult bound = open_bound_can_socket(interface_name, descriptor); !bound.ok()) return bound;
  // Send only: without a filter the kernel queues no received frame for this socket.
  if (setsockopt(descriptor, SOL_CAN_RAW, CAN_RAW_FILTER, nullptr, 0) != 0) {
    OpenResult result = open_failure(OpenError::option_failed, "setsockopt(CAN_RAW_FILTER)");
    close(descriptor);
    return result;
  }
  descriptor_ = descriptor;
  return {};
}

bool OdriveEmergencyStop::send() noexcept {
  sends_.fetch_add(1);
  bool all = descriptor_ >= 0;
  for (const can_frame& frame : frames_) {
    if (descriptor_ < 0 || ::write(descriptor_, &frame, sizeof(frame)) != static_cast<ssize_t>(sizeof(frame))) {
      failures_.fetch_add(1);
      all = false;
    }
  }
  return all;
}

}  // namespace leash::hal::can
