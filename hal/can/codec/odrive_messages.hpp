#pragma once
// ODrive CAN Simple messages for the wheel axes (docs/can/protocol.md). Units are ODrive's: positions in
// revolutions (turns) of the motor, velocities in rev/s; converting to wheel radians is the driver's job.
//
//   const Encoded frame = odrive::encode(ids.left_axis, odrive::SetInputVel{.input_vel_revps = 1.5F});
//   const auto estimates = odrive::decode<odrive::EncoderEstimates>(ids.left_axis, received);
//   if (estimates.ok()) use(estimates.message.vel_estimate_revps);
//
// Every function is noexcept, allocates nothing and accepts any frame. Each message lists its signals once, in
// fields(), for both directions.

#include <cstdint>

#include "hal/can/codec/can_frame.hpp"
#include "hal/can/codec/codec_result.hpp"
#include "hal/can/codec/message_codec.hpp"
#include "hal/can/codec/odrive_layouts.hpp"

namespace leash::hal::can::odrive {

/// ODrive's AxisState (firmware 0.5).
enum class AxisState : std::uint32_t {
  undefined = 0,
  idle = 1,
  startup_sequence = 2,
  full_calibration_sequence = 3,
  motor_calibration = 4,
  sensorless_control = 5,
  encoder_index_search = 6,
  encoder_offset_calibration = 7,
  closed_loop_control = 8,
  lockin_spin = 9,
  encoder_dir_find = 10,
  homing = 11,
  encoder_hall_polarity_calibration = 12,
  encoder_hall_phase_calibration = 13,
};

enum class ControlMode : std::uint32_t {
  voltage_control = 0,
  torque_control = 1,
  velocity_control = 2,
  position_control = 3,
};

enum class InputMode : std::uint32_t {
  inactive = 0,
  passthrough = 1,
  vel_ramp = 2,
  pos_filter = 3,
  mix_channels = 4,
  trap_traj = 5,
  torque_ramp = 6,
  mirror = 7,
  tuning = 8,
};

/// Axis -> leash, every 100 ms.
struct Heartbeat {
  static constexpr const MessageLayout& kLayout = layouts::kHeartbeat;

  std::uint32_t axis_error = 0;  ///< ODrive AxisError bits; 0 is no error
  /// Axis_State as ODrive's DBC reads it: the 32 bits from byte 4. Firmware 0.5.2 and later sends the state in byte 4
  /// alone and flags in bytes 5 to 7 (bit 31 here is "trajectory done"), so read the state with current_state().
  std::uint32_t axis_state = 0;

  /// The state byte; may hold a value AxisState does not name.
  AxisState current_state() const noexcept { return static_cast<AxisState>(axis_state & 0xFFU); }

  template <typename Fields>
  void fields(Fields& fields) noexcept {
    fields.integer(signals::kAxisError, axis_error);
    fields.integer(signals::kAxisState, axis_state);
  }

  bool operator==(const Heartbeat&) const = default;
};

/// leash -> axis, on a safety stop: the axis disarms and reports ESTOP_REQUESTED until Clear_Errors.
struct Estop {
  static constexpr const MessageLayout& kLayout = layouts::kEstop;

  template <typename Fields>
  void fields(Fields& /*no signals*/) noexcept {}

  bool operator==(const Estop&) const = default;
};

/// leash -> axis, on events.
struct SetAxisState {
  static constexpr const MessageLayout& kLayout = layouts::kSetAxisState;

  AxisState requested_state = AxisState::idle;

  template <typename Fields>
  void fields(Fields& fields) noexcept {
    fields.integer(signals::kAxisRequestedState, requested_state);
  }

  bool operator==(const SetAxisState&) const = default;
};

/// Axis -> leash, every 10 ms.
struct EncoderEstimates {
  static constexpr const MessageLayout& kLayout = layouts::kEncoderEstimates;

  float pos_estimate_rev = 0.0F;
  float vel_estimate_revps = 0.0F;

  template <typename Fields>
  void fields(Fields& fields) noexcept {
    fields.float32(signals::kPosEstimate, pos_estimate_rev);
    fields.float32(signals::kVelEstimate, vel_estimate_revps);
  }

  bool operator==(const EncoderEstimates&) const = default;
};

/// leash -> axis, on events (once before closed-loop control).
struct SetControllerMode {
  static constexpr const MessageLayout& kLayout = layouts::kSetControllerMode;

  ControlMode control_mode = ControlMode::velocity_control;
  InputMode input_mode = InputMode::passthrough;

  template <typename Fields>
  void fields(Fields& fields) noexcept {
    fields.integer(signals::kControlMode, control_mode);
    fields.integer(signals::kInputMode, input_mode);
  }

  bool operator==(const SetControllerMode&) const = default;
};

/// leash -> axis, every control step (50 ms).
struct SetInputVel {
  static constexpr const MessageLayout& kLayout = layouts::kSetInputVel;

  float input_vel_revps = 0.0F;
  float input_torque_ff_nm = 0.0F;

  template <typename Fields>
  void fields(Fields& fields) noexcept {
    fields.float32(signals::kInputVel, input_vel_revps);
    fields.float32(signals::kInputTorqueFf, input_torque_ff_nm);
  }

  bool operator==(const SetInputVel&) const = default;
};

/// leash -> axis, on request.
struct ClearErrors {
  static constexpr const MessageLayout& kLayout = layouts::kClearErrors;

  template <typename Fields>
  void fields(Fields& /*no signals*/) noexcept {}

  bool operator==(const ClearErrors&) const = default;
};

// encode(node_id, message) and decode<Message>(node_id, frame), the same for every message (message_codec.hpp).
// Errors: invalid_node_id, wrong_id and wrong_length (decode), not_finite (a NaN or infinite float), out_of_range
// (an enumerator ODrive does not define).
using can::decode;
using can::encode;

}  // namespace leash::hal::can::odrive
