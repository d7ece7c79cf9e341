#include "hal/can/emulator/odrive_axis_device.hpp"

#include "hal/can/codec/node_ids.hpp"
#include "hal/can/transport/subscribe_or_throw.hpp"

namespace leash::hal::can::emulator {

OdriveAxisDevice::OdriveAxisDevice(CanBus& bus, const OdriveAxisDeviceParameters& parameters)
    : bus_(bus),
      parameters_(parameters),
      heartbeat_(odrive::layouts::kHeartbeat.cycle_time_ms * 1e-3),
      estimates_schedule_(odrive::layouts::kEncoderEstimates.cycle_time_ms * 1e-3) {
  for (const MessageLayout* layout : {&odrive::layouts::kEstop, &odrive::layouts::kSetAxisState,
                                      &odrive::layouts::kSetControllerMode, &odrive::layouts::kSetInputVel,
                                      &odrive::layouts::kClearErrors}) {
    subscribe_or_throw(bus, parameters.node_id, *layout, *this);
  }
}

CodecError OdriveAxisDevice::receive(const CanFrame& frame, double /*now_s*/) noexcept {
  const CodecError error = apply(frame);
  ++(error == CodecError::none ? counters_.commands : counters_.rejected);
  return error;
}

CodecError OdriveAxisDevice::apply(const CanFrame& frame) noexcept {
  const std::uint8_t node = parameters_.node_id;
  switch (message_id_of(frame.id)) {
    case odrive::layouts::kSetAxisState.message_id: {
      const auto decoded = odrive::decode<odrive::SetAxisState>(node, frame);
      if (decoded.ok()) request_state(decoded.message.requested_state);
      return decoded.error;
    }
    case odrive::layouts::kSetControllerMode.message_id: {
      const auto decoded = odrive::decode<odrive::SetControllerMode>(node, frame);
      if (decoded.ok()) {
        control_mode_ = decoded.message.control_mode;
        input_mode_ = decoded.message.input_mode;
      }
      return decoded.error;
    }
    case odrive::layouts::kSetInputVel.message_id: {
      const auto decoded = odrive::decode<odrive::SetInputVel>(node, frame);
      if (decoded.ok()) input_vel_revps_ = decoded.message.input_vel_revps;
      return decoded.error;
    }
    case odrive::layouts::kEstop.message_id: {
      const auto decoded = odrive::decode<odrive::Estop>(node, frame);
      if (decoded.ok()) inject_error(kAxisErrorEstopRequested);
      return decoded.error;
    }
    case odrive::layouts::kClearErrors.message_id: {
      const auto decoded = odrive::decode<odrive::ClearErrors>(node, frame);
      if (decoded.ok()) axis_error_ = 0;
      return decoded.error;
    }
    default: return CodecError::wrong_id;
  }
}

void OdriveAxisDevice::request_state(odrive::AxisState requested) noexcept {
  // Like the firmware, an axis with an error stays idle; the emulator plays idle and closed loop only (no
  // calibration sequences).
  const bool playable = requested == odrive::AxisState::idle || requested == odrive::AxisState::closed_loop_control;
  if (!playable || (requested != odrive::AxisState::idle && axis_error_ != 0U)) {
    ++counters_.refused_states;
    return;
  }
  state_ = requested;
  if (requested == odrive::AxisState::closed_loop_control) input_vel_revps_ = 0.0F;
}

void OdriveAxisDevice::inject_error(std::uint32_t axis_error) noexcept {
  axis_error_ |= axis_error;
  state_ = odrive::AxisState::idle;
}

float OdriveAxisDevice::velocity_setpoint_revps() const noexcept {
  const bool velocity_control = state_ == odrive::AxisState::closed_loop_control &&
                                control_mode_ == odrive::ControlMode::velocity_control;
  return velocity_control ? input_vel_revps_ : 0.0F;
}

template <typename Message>
void OdriveAxisDevice::send(const Message& message, double now_s) noexcept {
  const Encoded encoded = odrive::encode(parameters_.node_id, message);
  const bool sent = encoded.ok() && bus_.send(encoded.frame, now_s + parameters_.tx_deadline_s);
  ++(sent ? counters_.sent : counters_.dropped);
}

void OdriveAxisDevice::tick(double now_s) noexcept {
  const bool heartbeat_due = heartbeat_.due(now_s);
  const bool estimates_due = estimates_schedule_.due(now_s);
  if (silent_) return;
  if (heartbeat_due) {
    const std::uint32_t flags = parameters_.firmware_flags ? 0x80000000U : 0U;
    send(odrive::Heartbeat{.axis_error = axis_error_, .axis_state = static_cast<std::uint32_t>(state_) | flags}, now_s);
  }
  if (estimates_due) send(estimates_, now_s);
}

}  // namespace leash::hal::can::emulator
