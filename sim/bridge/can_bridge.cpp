#include "sim/bridge/can_bridge.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace leash::sim::bridge {
namespace {

namespace io_node = hal::can::io_node;
constexpr float kRadPerRev = 2.0F * std::numbers::pi_v<float>;

/// A sample's status as the IO node reports it; stale is the node's no_data (the device stopped answering it).
io_node::DeviceStatus device_status(SampleStatus status) noexcept {
  switch (status) {
    case SampleStatus::ok: return io_node::DeviceStatus::ok;
    case SampleStatus::stale: return io_node::DeviceStatus::no_data;
    case SampleStatus::out_of_range: return io_node::DeviceStatus::out_of_range;
    case SampleStatus::fault: return io_node::DeviceStatus::fault;
  }
  return io_node::DeviceStatus::fault;
}

/// What the node's gripper reports: the jaws holding an object, classed by the width they stopped at.
io_node::GripperWidthState width_state(const GripperState& state, const GripperParameters& widths) noexcept {
  if (!state.holding) return io_node::GripperWidthState::none;
  return classify_gripper_width(state.width_m, widths) == GripperWidthClass::small_object
             ? io_node::GripperWidthState::small
             : io_node::GripperWidthState::big;
}

/// The wire says close to a width; the simulated gripper needs to know which object it closes on: the one whose
/// width the command is nearer (the controller sends its GripperParameters' widths).
GripperCommand gripper_command(const io_node::GripperCommand& command, const GripperParameters& widths) noexcept {
  if (command.motion == io_node::GripperMotion::open) return {GripperAction::open, command.target_width_m};
  const bool small = std::fabs(command.target_width_m - widths.small_object_width_m) <
                     std::fabs(command.target_width_m - widths.big_object_width_m);
  return {small ? GripperAction::close_small : GripperAction::close_big, command.target_width_m};
}

const CanBridgeParameters& checked(const CanBridgeParameters& parameters) {
  for (const double period_s : {parameters.physics_tick_s, parameters.teacher_period_s, parameters.max_lag_s}) {
    if (!std::isfinite(period_s) || period_s <= 0.0) {
      throw std::invalid_argument("CanBridge: physics_tick_s, teacher_period_s and max_lag_s must be positive");
    }
  }
  return parameters;
}

}  // namespace

CanBridge::CanBridge(hal::can::CanBus& bus, const WorldDescription& world, const CanBridgeParameters& parameters,
                     double start_s, hal::SharedFrameWriter* frames)
    : parameters_(checked(parameters)),
      robot_(world, parameters.robot),
      left_(bus, {.node_id = parameters.ids.left_axis}),
      right_(bus, {.node_id = parameters.ids.right_axis}),
      io_node_(bus, {.node_id = parameters.ids.io_node}, start_s),
      frames_(frames),
      teacher_(parameters.teacher),
      circuit_(parameters.circuit),
      pick_and_place_(world, parameters.pick_and_place),
      clock_offset_s_(start_s),
      ticks_per_teach_(std::max<std::uint64_t>(
          1, static_cast<std::uint64_t>(std::lround(parameters.teacher_period_s / parameters.physics_tick_s)))) {
  if (parameters.kind == ScenarioKind::pick_and_place && !pick_and_place_.valid()) {
    throw std::runtime_error(PickAndPlaceTask::required_blocks(parameters.pick_and_place));
  }
  teach();
  update_readings();
}

void CanBridge::step(double now_s) {
  apply_commands();
  const double tick_s = parameters_.physics_tick_s;
  if (now_s - clock_offset_s_ - robot_.time_s() > parameters_.max_lag_s) {
    const double slip_s = now_s - clock_offset_s_ - robot_.time_s() - tick_s;
    clock_offset_s_ += slip_s;
    counters_.slipped_s += slip_s;
  }
  bool moved = false;
  while (robot_.time_s() + tick_s <= now_s - clock_offset_s_) {
    tick();
    moved = true;
  }
  if (moved) update_readings();
  left_.tick(now_s);
  right_.tick(now_s);
  io_node_.tick(now_s);
}

void CanBridge::apply_commands() {
  const float left_revps = left_.velocity_setpoint_revps();
  const float right_revps = right_.velocity_setpoint_revps();
  // The drivers' defaults: direct drive, neither motor mirrored, so one motor turn is one wheel turn forward.
  robot_.wheels().command(left_revps * kRadPerRev, right_revps * kRadPerRev);
  if (left_revps != 0.0F || right_revps != 0.0F) ++counters_.wheel_commands;

  const hal::can::emulator::IoNodeCommands& commands = io_node_.commands();
  if (commands.pan_commands != pan_commands_seen_) {
    pan_commands_seen_ = commands.pan_commands;
    robot_.pan_servo().command(commands.pan.target_angle_rad, commands.pan.speed_limit_radps);
    ++counters_.pan_commands;
  }
  if (commands.gripper_commands != gripper_commands_seen_) {
    gripper_commands_seen_ = commands.gripper_commands;
    robot_.gripper().command(gripper_command(commands.gripper, parameters_.robot.gripper.widths));
    ++counters_.gripper_commands;
  }
}

void CanBridge::tick() {
  robot_.tick(parameters_.physics_tick_s);
  ++counters_.ticks;
  if (counters_.ticks % ticks_per_teach_ == 0) teach();
  if (frames_ == nullptr) return;
  const Sample<CameraFrame> frame = robot_.camera().read();
  if (frame.status == SampleStatus::ok && frame.value.image != nullptr) {
    frames_->publish(*frame.value.image, frame.value.pan_angle_rad, frame.stamp_s + clock_offset_s_);
  }
}

Guidance CanBridge::guide() {
  const Pose2D pose = robot_.pose();
  if (parameters_.kind == ScenarioKind::circuit) return circuit_.update(pose, GripperWidthClass::open);
  // As in SilScenario: objects alternate, small first.
  const ObjectSize next = pick_and_place_.rounds_completed() % 2 == 0 ? ObjectSize::small : ObjectSize::big;
  return pick_and_place_.update(pose, robot_.time_s(), next);
}

void CanBridge::teach() {
  const Pose2D pose = robot_.pose();
  const Guidance guidance = guide();
  if (guidance.round_completed) {
    const char* object = parameters_.kind == ScenarioKind::circuit ? "none" : to_string(pick_and_place_.object());
    rounds_.push_back({object, teacher_.corrections() - corrections_at_round_start_, robot_.time_s()});
    corrections_at_round_start_ = teacher_.corrections();
  }
  const bool standing = standing_still_.update(pose, robot_.time_s());
  const float axis = teacher_.turn_axis(pose.heading_rad, guidance.desired_heading_rad, robot_.time_s(), true,
                                        standing || guidance.into_block, guidance.overshoot_rad);
  if (guidance.press != GripperAction::hold_current) {
    held_press_ = guidance.press;
    press_released_s_ = robot_.time_s() + parameters_.button_hold_s;
  }
  if (robot_.time_s() >= press_released_s_) held_press_ = GripperAction::hold_current;
  robot_.set_joystick(axis, held_press_, parameters_.teaching);
}

void CanBridge::update_readings() {
  hal::can::emulator::IoNodeReadings& readings = io_node_.readings();
  const Sample<PanServoState> pan = robot_.pan_servo().read();
  readings.pan.angle_rad = pan.value.angle_rad;
  readings.pan.moving = pan.value.moving;
  readings.pan.status = device_status(pan.status);

  const Sample<float> heading = robot_.compass().read();
  readings.compass.heading_rad = heading.value;
  readings.compass.status = device_status(heading.status);

  const Sample<float> range = robot_.ultrasonic().read();
  readings.ultrasonic.range_m = range.value;
  readings.ultrasonic.status = device_status(range.status);

  const Sample<GripperState> gripper = robot_.gripper().read();
  readings.gripper.width_m = gripper.value.width_m;
  readings.gripper.width_state = width_state(gripper.value, parameters_.robot.gripper.widths);
  readings.gripper.status = device_status(gripper.status);

  const JoystickState& pad = robot_.joystick().state();
  for (int axis = 0; axis < io_node::Joystick::kAxisCount; ++axis) {
    readings.joystick.axes[static_cast<std::size_t>(axis)] = pad.axes[static_cast<std::size_t>(axis)];
  }
  readings.joystick.buttons = static_cast<std::uint16_t>(pad.buttons);
  readings.joystick.connected = pad.connected;
  readings.joystick.status = io_node::DeviceStatus::ok;

  const Sample<WheelState> wheels = robot_.wheels().read();
  for (WheelSide side : {WheelSide::left, WheelSide::right}) {
    const auto index = static_cast<std::size_t>(side);
    (side == WheelSide::left ? left_ : right_)
        .set_estimates(wheels.value.position_rad[index] / kRadPerRev, wheels.value.velocity_radps[index] / kRadPerRev);
  }
}

}  // namespace leash::sim::bridge
