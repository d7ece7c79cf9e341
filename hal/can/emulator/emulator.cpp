#include "hal/can/emulator/emulator.hpp"

#include <algorithm>
#include <cmath>

namespace leash::hal::can::emulator {
namespace {

float move_toward(float value, float target, float max_step) noexcept {
  return value + std::clamp(target - value, -max_step, max_step);
}

}  // namespace

Emulator::Emulator(CanBus& bus, const EmulatorParameters& parameters, double start_s)
    : parameters_(parameters), last_s_(start_s) {
  if (parameters.play_axes) {
    left_.emplace(bus, OdriveAxisDeviceParameters{.node_id = parameters.ids.left_axis,
                                                  .firmware_flags = parameters.firmware_flags});
    right_.emplace(bus, OdriveAxisDeviceParameters{.node_id = parameters.ids.right_axis,
                                                   .firmware_flags = parameters.firmware_flags});
  }
  if (parameters.play_io_node) {
    io_node_.emplace(bus, IoNodeDeviceParameters{.node_id = parameters.ids.io_node}, start_s);
    io_node_->readings().compass.heading_rad = parameters.initial_heading_rad;
    io_node_->readings().ultrasonic.range_m = parameters.initial_range_m;
  }
}

OdriveAxisDevice* Emulator::axis(WheelSide side) noexcept {
  std::optional<OdriveAxisDevice>& axis = side == WheelSide::left ? left_ : right_;
  return axis ? &*axis : nullptr;
}

void Emulator::step(double now_s) noexcept {
  const auto dt_s = static_cast<float>(std::max(0.0, now_s - last_s_));
  last_s_ = now_s;
  move_axes(dt_s);
  move_io_devices(dt_s);
  for (std::optional<OdriveAxisDevice>* axis : {&left_, &right_}) {
    if (*axis) (*axis)->tick(now_s);
  }
  if (io_node_) io_node_->tick(now_s);
}

void Emulator::move_axes(float dt_s) noexcept {
  for (std::optional<OdriveAxisDevice>* axis : {&left_, &right_}) {
    if (!*axis) continue;
    // An ideal motor: it turns at the set point at once.
    const float velocity_revps = (*axis)->velocity_setpoint_revps();
    (*axis)->set_estimates((*axis)->estimates().pos_estimate_rev + velocity_revps * dt_s, velocity_revps);
  }
}

void Emulator::move_io_devices(float dt_s) noexcept {
  if (!io_node_) return;
  const IoNodeCommands& commands = io_node_->commands();
  IoNodeReadings& readings = io_node_->readings();
  if (commands.pan_commands > 0) {
    const float target_rad = commands.pan.target_angle_rad;
    readings.pan.angle_rad = move_toward(readings.pan.angle_rad, target_rad, commands.pan.speed_limit_radps * dt_s);
    readings.pan.moving = readings.pan.angle_rad != target_rad;
  }
  if (commands.gripper_commands != gripper_commands_seen_) {
    gripper_commands_seen_ = commands.gripper_commands;
    gripper_target_m_ = commands.gripper.target_width_m;
    gripper_closing_ = commands.gripper.motion == io_node::GripperMotion::close;
  }
  const float gripper_step_m = parameters_.gripper_speed_mps * dt_s;
  readings.gripper.width_m = move_toward(readings.gripper.width_m, gripper_target_m_, gripper_step_m);
  const bool holding = gripper_closing_ && readings.gripper.width_m == gripper_target_m_;
  const bool small = std::fabs(gripper_target_m_ - parameters_.small_object_width_m) <
                     std::fabs(gripper_target_m_ - parameters_.big_object_width_m);
  readings.gripper.width_state = !holding ? io_node::GripperWidthState::none
                                 : small  ? io_node::GripperWidthState::small
                                          : io_node::GripperWidthState::big;
}

}  // namespace leash::hal::can::emulator
