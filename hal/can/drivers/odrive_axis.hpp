#pragma once
// One ODrive axis as leash's wheel driver sees it: its Heartbeat (100 ms) and Get_Encoder_Estimates (10 ms) coming
// in, each watched for staleness, and the CAN Simple commands going out. CanWheelMotors drives two of them.

#include <cstdint>

#include "firmware/io/sample.hpp"
#include "hal/can/codec/odrive_messages.hpp"
#include "hal/can/drivers/periodic_frame_watch.hpp"
#include "hal/can/transport/can_bus.hpp"

namespace leash::hal::can {

struct OdriveAxisCounters {
  std::uint64_t out_of_range = 0;  ///< encoder estimates that were NaN or infinite
  std::uint64_t malformed = 0;     ///< heartbeat or estimate frames with a wrong length
  std::uint64_t dropped_commands = 0;  ///< commands not encodable (a NaN speed) or dropped by the bus
};

class OdriveAxis final : public CanReceiver {
 public:
  /// Subscribes to the axis's Heartbeat and Get_Encoder_Estimates; throws std::runtime_error when the bus refuses.
  OdriveAxis(CanBus& bus, std::uint8_t node_id, double stale_after_periods);

  CodecError receive(const CanFrame& frame, double now_s) noexcept override;

  /// Each sends one command before deadline_s; false when it was dropped (and counted).
  bool send_velocity(float velocity_revps, double deadline_s) noexcept;
  bool send_state(odrive::AxisState state, double deadline_s) noexcept;
  bool send_controller_mode(odrive::InputMode input_mode, double deadline_s) noexcept;
  bool send_estop(double deadline_s) noexcept;
  bool send_clear_errors(double deadline_s) noexcept;

  /// stale (no heartbeat, or no estimate), fault (axis error in a fresh heartbeat), out_of_range (the last estimate
  /// was not finite) or ok. A fresh heartbeat's error wins over stale estimates: the axis says what is wrong.
  SampleStatus status(double now_s) const noexcept;
  bool heartbeat_fresh(double now_s) const noexcept { return !heartbeat_watch_.stale(now_s); }
  /// From the last heartbeat, with the firmware 0.5.2 flag bits masked off (Heartbeat::current_state()).
  odrive::AxisState state() const noexcept { return state_; }
  std::uint32_t axis_error() const noexcept { return axis_error_; }
  /// The last finite estimate that came while the axis reported no error, and when it came.
  const odrive::EncoderEstimates& estimates() const noexcept { return estimates_; }
  double estimates_stamp_s() const noexcept { return estimates_stamp_s_; }

  const PeriodicFrameWatch& heartbeat_watch() const noexcept { return heartbeat_watch_; }
  const PeriodicFrameWatch& estimates_watch() const noexcept { return estimates_watch_; }
  const OdriveAxisCounters& counters() const noexcept { return counters_; }

 private:
  template <typename Message>
  bool send(const Message& message, double deadline_s) noexcept;
  CodecError receive_heartbeat(const CanFrame& frame, double now_s) noexcept;
  CodecError receive_estimates(const CanFrame& frame, double now_s) noexcept;

  CanBus& bus_;
  std::uint8_t node_id_;
  PeriodicFrameWatch heartbeat_watch_;
  PeriodicFrameWatch estimates_watch_;
  odrive::AxisState state_ = odrive::AxisState::undefined;
  std::uint32_t axis_error_ = 0;
  odrive::EncoderEstimates estimates_;
  double estimates_stamp_s_ = 0.0;
  bool estimates_finite_ = true;
  OdriveAxisCounters counters_;
};

}  // namespace leash::hal::can
