#include "host/telemetry/remote_command.hpp"

#include <cmath>

#include "host/telemetry/message_mapping.hpp"

namespace leash::telemetry {

RemoteCommand command_from_joy(const sensor_msgs_msg_dds__Joy_& joy) {
  RemoteCommand command;
  command.stamp_wall_s = from_time(joy.header.stamp);
  command.has_axes = joy.axes._length > 0 && joy.axes._buffer != nullptr;
  command.in_range = command.has_axes;
  for (std::uint32_t i = 0; command.has_axes && i < joy.axes._length; ++i) {
    const float axis = joy.axes._buffer[i];
    // Every axis, also those the robot does not use: a sender that puts garbage anywhere is not trusted.
    if (!std::isfinite(axis) || axis < -1.0F || axis > 1.0F) command.in_range = false;
    if (i < kJoystickAxes) command.state.axes[i] = axis;
  }
  for (std::uint32_t i = 0; joy.buttons._buffer != nullptr && i < joy.buttons._length && i < kJoystickButtons; ++i) {
    if (joy.buttons._buffer[i] != 0) command.state.buttons |= 1U << i;
  }
  command.state.connected = true;
  return command;
}

bool RemoteCommandGate::fresh(double stamp_wall_s, double now_wall_s) const {
  const double age_s = now_wall_s - stamp_wall_s;
  return age_s <= limits_.max_age_s && age_s >= -limits_.max_lead_s;
}

CommandVerdict RemoteCommandGate::take(const RemoteCommand& command, double now_wall_s, double now_control_s) {
  newest_ = command;
  have_newest_ = true;
  if (!command.has_axes || !command.in_range) return CommandVerdict::refused;
  if (!fresh(command.stamp_wall_s, now_wall_s)) return CommandVerdict::stale;
  last_accepted_.value = command.state;
  last_accepted_.stamp_s = now_control_s - (now_wall_s - command.stamp_wall_s);
  return CommandVerdict::accepted;
}

Sample<JoystickState> RemoteCommandGate::sample(double now_wall_s) const {
  Sample<JoystickState> result = last_accepted_;
  if (!have_newest_ || !fresh(newest_.stamp_wall_s, now_wall_s)) {
    result.status = SampleStatus::stale;
  } else if (!newest_.has_axes || !newest_.in_range) {
    result.status = SampleStatus::out_of_range;
  } else {
    result.status = SampleStatus::ok;
  }
  return result;
}

}  // namespace leash::telemetry
