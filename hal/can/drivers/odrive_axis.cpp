#include "hal/can/drivers/odrive_axis.hpp"

#include "hal/can/codec/node_ids.hpp"
#include "hal/can/transport/subscribe_or_throw.hpp"

namespace leash::hal::can {

OdriveAxis::OdriveAxis(CanBus& bus, std::uint8_t node_id, double stale_after_periods)
    : bus_(bus),
      node_id_(node_id),
      heartbeat_watch_(odrive::layouts::kHeartbeat, stale_after_periods),
      estimates_watch_(odrive::layouts::kEncoderEstimates, stale_after_periods) {
  subscribe_or_throw(bus, node_id, odrive::layouts::kHeartbeat, *this);
  subscribe_or_throw(bus, node_id, odrive::layouts::kEncoderEstimates, *this);
}

CodecError OdriveAxis::receive(const CanFrame& frame, double now_s) noexcept {
  switch (message_id_of(frame.id)) {
    case odrive::layouts::kHeartbeat.message_id: return receive_heartbeat(frame, now_s);
    case odrive::layouts::kEncoderEstimates.message_id: return receive_estimates(frame, now_s);
    default: return CodecError::wrong_id;
  }
}

CodecError OdriveAxis::receive_heartbeat(const CanFrame& frame, double now_s) noexcept {
  const Decoded<odrive::Heartbeat> decoded = odrive::decode<odrive::Heartbeat>(node_id_, frame);
  if (!decoded.ok()) {
    ++counters_.malformed;  // every 32-bit value decodes: only the length can be wrong
    return decoded.error;
  }
  heartbeat_watch_.arrived(now_s);
  axis_error_ = decoded.message.axis_error;
  state_ = decoded.message.current_state();
  return CodecError::none;
}

CodecError OdriveAxis::receive_estimates(const CanFrame& frame, double now_s) noexcept {
  const Decoded<odrive::EncoderEstimates> decoded = odrive::decode<odrive::EncoderEstimates>(node_id_, frame);
  if (decoded.error == CodecError::wrong_length) {
    ++counters_.malformed;
    return decoded.error;
  }
  estimates_watch_.arrived(now_s);
  estimates_finite_ = decoded.ok();
  if (!decoded.ok()) {
    ++counters_.out_of_range;
    return decoded.error;
  }
  // The sample keeps the last value read while the axis was healthy (hal: a sample that is not ok keeps the last).
  if (axis_error_ == 0U) {
    estimates_ = decoded.message;
    estimates_stamp_s_ = now_s;
  }
  return CodecError::none;
}

SampleStatus OdriveAxis::status(double now_s) const noexcept {
  if (heartbeat_watch_.stale(now_s)) return SampleStatus::stale;
  if (axis_error_ != 0U) return SampleStatus::fault;
  if (estimates_watch_.stale(now_s)) return SampleStatus::stale;
  return estimates_finite_ ? SampleStatus::ok : SampleStatus::out_of_range;
}

template <typename Message>
bool OdriveAxis::send(const Message& message, double deadline_s) noexcept {
  const Encoded encoded = odrive::encode(node_id_, message);
  if (encoded.ok() && bus_.send(encoded.frame, deadline_s)) return true;
  ++counters_.dropped_commands;
  return false;
}

bool OdriveAxis::send_velocity(float velocity_revps, double deadline_s) noexcept {
  return send(odrive::SetInputVel{.input_vel_revps = velocity_revps}, deadline_s);
}

bool OdriveAxis::send_state(odrive::AxisState state, double deadline_s) noexcept {
  return send(odrive::SetAxisState{.requested_state = state}, deadline_s);
}

bool OdriveAxis::send_controller_mode(odrive::InputMode input_mode, double deadline_s) noexcept {
  const odrive::SetControllerMode mode{.control_mode = odrive::ControlMode::velocity_control,
                                       .input_mode = input_mode};
  return send(mode, deadline_s);
}

bool OdriveAxis::send_estop(double deadline_s) noexcept { return send(odrive::Estop{}, deadline_s); }

bool OdriveAxis::send_clear_errors(double deadline_s) noexcept { return send(odrive::ClearErrors{}, deadline_s); }

}  // namespace leash::hal::can
