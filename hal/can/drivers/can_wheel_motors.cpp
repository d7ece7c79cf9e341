#include "hal/can/drivers/can_wheel_motors.hpp"

#include <cmath>
#include <numbers>

namespace leash::hal::can {
namespace {

constexpr float kTwoPi = 2.0F * std::numbers::pi_v<float>;

/// fault before stale before out_of_range before ok: what the controller must hear first.
int severity(SampleStatus status) noexcept {
  switch (status) {
    case SampleStatus::fault: return 3;
    case SampleStatus::stale: return 2;
    case SampleStatus::out_of_range: return 1;
    case SampleStatus::ok: return 0;
  }
  return 3;
}

}  // namespace

CanWheelMotors::CanWheelMotors(CanBus& bus, const Clock& clock, const CanWheelMotorsParameters& parameters)
    : bus_(bus),
      clock_(clock),
      parameters_(parameters),
      axes_{OdriveAxis(bus, parameters.left_node_id, parameters.stale_after_periods),
            OdriveAxis(bus, parameters.right_node_id, parameters.stale_after_periods)} {}

float CanWheelMotors::to_revps(WheelSide side, float radps) const noexcept {
  const float direction = parameters_.direction[static_cast<std::size_t>(side)];
  return radps / kTwoPi * parameters_.motor_turns_per_wheel_turn * direction;
}

float CanWheelMotors::to_rad(WheelSide side, float rev) const noexcept {
  const float direction = parameters_.direction[static_cast<std::size_t>(side)];
  return rev * kTwoPi / parameters_.motor_turns_per_wheel_turn * direction;
}

void CanWheelMotors::command(float left_radps, float right_radps) noexcept {
  const double now_s = clock_.now_s();
  if (!std::isfinite(left_radps) || !std::isfinite(right_radps)) {
    ++dropped_commands_;
    return;
  }
  if (wanted_ != odrive::AxisState::closed_loop_control) {
    request_state(odrive::AxisState::closed_loop_control, now_s);
  } else {
    retry_state(now_s);
  }
  const double deadline_s = now_s + parameters_.tx_deadline_s;
  const bool left_sent = axes_[0].send_velocity(to_revps(WheelSide::left, left_radps), deadline_s);
  const bool right_sent = axes_[1].send_velocity(to_revps(WheelSide::right, right_radps), deadline_s);
  if (!left_sent || !right_sent) ++dropped_commands_;
}

void CanWheelMotors::stop() noexcept {
  const double now_s = clock_.now_s();
  const double deadline_s = now_s + parameters_.tx_deadline_s;
  for (OdriveAxis& axis : axes_) axis.send_velocity(0.0F, deadline_s);
  if (wanted_ != odrive::AxisState::idle) {
    ++stops_;
    request_state(odrive::AxisState::idle, now_s);
  } else {
    retry_state(now_s);
  }
}

void CanWheelMotors::clear_errors() noexcept {
  const double deadline_s = clock_.now_s() + parameters_.tx_deadline_s;
  for (OdriveAxis& axis : axes_) axis.send_clear_errors(deadline_s);
}

void CanWheelMotors::request_state(odrive::AxisState wanted, double now_s) noexcept {
  const double deadline_s = now_s + parameters_.tx_deadline_s;
  wanted_ = wanted;
  last_request_s_ = now_s;
  for (OdriveAxis& axis : axes_) {
    if (wanted == odrive::AxisState::idle && parameters_.estop_on_stop) {
      axis.send_estop(deadline_s);
      continue;
    }
    if (wanted == odrive::AxisState::closed_loop_control) {
      // After an Estop the axis refuses closed loop until its ESTOP_REQUESTED error is cleared.
      if (parameters_.estop_on_stop) axis.send_clear_errors(deadline_s);
      axis.send_controller_mode(parameters_.input_mode, deadline_s);
    }
    axis.send_state(wanted, deadline_s);
  }
}

void CanWheelMotors::retry_state(double now_s) noexcept {
  if (now_s - last_request_s_ < parameters_.state_retry_s) return;
  const double deadline_s = now_s + parameters_.tx_deadline_s;
  bool asked = false;
  for (OdriveAxis& axis : axes_) {
    // An axis with an error refuses closed loop; it waits for clear_errors(). An idle one after Estop is as wanted.
    const bool wrong_state = axis.heartbeat_fresh(now_s) && axis.state() != wanted_ && axis.axis_error() == 0U;
    if (!wrong_state) continue;
    if (wanted_ == odrive::AxisState::closed_loop_control) {
      axis.send_controller_mode(parameters_.input_mode, deadline_s);
    }
    axis.send_state(wanted_, deadline_s);
    asked = true;
  }
  if (asked) last_request_s_ = now_s;
}

Sample<WheelState> CanWheelMotors::read() noexcept {
  const double now_s = clock_.now_s();
  // The link is down: nothing the axes say can arrive, whatever came before.
  SampleStatus worst = bus_.bus_off() ? SampleStatus::fault : SampleStatus::ok;
  for (const OdriveAxis& axis : axes_) {
    const SampleStatus status = axis.status(now_s);
    if (severity(status) > severity(worst)) worst = status;
  }
  Sample<WheelState> sample;
  for (const WheelSide side : {WheelSide::left, WheelSide::right}) {
    const odrive::EncoderEstimates& estimates = axis(side).estimates();
    const auto index = static_cast<std::size_t>(side);
    sample.value.position_rad[index] = to_rad(side, estimates.pos_estimate_rev);
    sample.value.velocity_radps[index] = to_rad(side, estimates.vel_estimate_revps);
  }
  sample.stamp_s = std::min(axes_[0].estimates_stamp_s(), axes_[1].estimates_stamp_s());
  sample.status = worst;
  return sample;
}

}  // namespace leash::hal::can
