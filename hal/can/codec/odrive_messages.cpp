#include "hal/can/codec/odrive_messages.hpp"

#include "hal/can/codec/frame_packing.hpp"

namespace leash::hal::can::odrive {

namespace {
template <typename Enum>
std::int64_t raw(Enum value) noexcept {
  return static_cast<std::int64_t>(value);
}
}  // namespace

Encoded encode(std::uint8_t node_id, const Heartbeat& message) noexcept {
  FrameWriter writer(node_id, Heartbeat::kLayout);
  writer.put_integer(signals::kAxisError, message.axis_error);
  writer.put_integer(signals::kAxisState, message.axis_state);
  return writer.finish();
}

Encoded encode(std::uint8_t node_id, const Estop& /*message*/) noexcept {
  return FrameWriter(node_id, Estop::kLayout).finish();
}

Encoded encode(std::uint8_t node_id, const SetAxisState& message) noexcept {
  FrameWriter writer(node_id, SetAxisState::kLayout);
  writer.put_integer(signals::kAxisRequestedState, raw(message.requested_state));
  return writer.finish();
}

Encoded encode(std::uint8_t node_id, const EncoderEstimates& message) noexcept {
  FrameWriter writer(node_id, EncoderEstimates::kLayout);
  writer.put_float32(signals::kPosEstimate, message.pos_estimate_rev);
  writer.put_float32(signals::kVelEstimate, message.vel_estimate_revps);
  return writer.finish();
}

Encoded encode(std::uint8_t node_id, const SetControllerMode& message) noexcept {
  FrameWriter writer(node_id, SetControllerMode::kLayout);
  writer.put_integer(signals::kControlMode, raw(message.control_mode));
  writer.put_integer(signals::kInputMode, raw(message.input_mode));
  return writer.finish();
}

Encoded encode(std::uint8_t node_id, const SetInputVel& message) noexcept {
  FrameWriter writer(node_id, SetInputVel::kLayout);
  writer.put_float32(signals::kInputVel, message.input_vel_revps);
  writer.put_float32(signals::kInputTorqueFf, message.input_torque_ff_nm);
  return writer.finish();
}

Encoded encode(std::uint8_t node_id, const ClearErrors& /*message*/) noexcept {
  return FrameWriter(node_id, ClearErrors::kLayout).finish();
}

template <>
Decoded<Heartbeat> decode<Heartbeat>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  FrameReader reader(node_id, Heartbeat::kLayout, frame);
  Heartbeat message;
  message.axis_error = static_cast<std::uint32_t>(reader.integer(signals::kAxisError));
  message.axis_state = static_cast<std::uint32_t>(reader.integer(signals::kAxisState));
  return reader.finish(message);
}

template <>
Decoded<Estop> decode<Estop>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  return FrameReader(node_id, Estop::kLayout, frame).finish(Estop{});
}

template <>
Decoded<SetAxisState> decode<SetAxisState>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  FrameReader reader(node_id, SetAxisState::kLayout, frame);
  SetAxisState message;
  message.requested_state = static_cast<AxisState>(reader.integer(signals::kAxisRequestedState));
  return reader.finish(message);
}

template <>
Decoded<EncoderEstimates> decode<EncoderEstimates>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  FrameReader reader(node_id, EncoderEstimates::kLayout, frame);
  EncoderEstimates message;
  message.pos_estimate_rev = reader.float32(signals::kPosEstimate);
  message.vel_estimate_revps = reader.float32(signals::kVelEstimate);
  return reader.finish(message);
}

template <>
Decoded<SetControllerMode> decode<SetControllerMode>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  FrameReader reader(node_id, SetControllerMode::kLayout, frame);
  SetControllerMode message;
  message.control_mode = static_cast<ControlMode>(reader.integer(signals::kControlMode));
  message.input_mode = static_cast<InputMode>(reader.integer(signals::kInputMode));
  return reader.finish(message);
}

template <>
Decoded<SetInputVel> decode<SetInputVel>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  FrameReader reader(node_id, SetInputVel::kLayout, frame);
  SetInputVel message;
  message.input_vel_revps = reader.float32(signals::kInputVel);
  message.input_torque_ff_nm = reader.float32(signals::kInputTorqueFf);
  return reader.finish(message);
}

template <>
Decoded<ClearErrors> decode<ClearErrors>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  return FrameReader(node_id, ClearErrors::kLayout, frame).finish(ClearErrors{});
}

}  // namespace leash::hal::can::odrive
