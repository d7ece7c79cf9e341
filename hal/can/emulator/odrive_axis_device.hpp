#pragma once
// The device side of one ODrive axis speaking CAN Simple (firmware 0.5): it takes Set_Axis_State,
// Set_Controller_Mode, Set_Input_Vel, Estop and Clear_Errors, and sends Heartbeat (100 ms) and
// Get_Encoder_Estimates (10 ms). What the motor does is not its business: a model (the emulator's integrator, the
// simulator's physics) reads velocity_setpoint_revps() and reports back through set_estimates().

#include <cstdint>

#include "hal/can/codec/odrive_messages.hpp"
#include "hal/can/emulator/periodic_schedule.hpp"
#include "hal/can/transport/can_bus.hpp"

namespace leash::hal::can::emulator {

/// ODrive 0.5's AxisError bits that the emulator sets.
inline constexpr std::uint32_t kAxisErrorInvalidState = 0x00000001U;
inline constexpr std::uint32_t kAxisErrorEstopRequested = 0x00004000U;

struct OdriveAxisDeviceParameters {
  std::uint8_t node_id = 0;
  /// Firmware 0.5.2 and later set flag bits above the state byte in the heartbeat; bit 31 ("trajectory done") is
  /// normally set. True sends it, so drivers must read Heartbeat::current_state().
  bool firmware_flags = true;
  double tx_deadline_s = 0.005;  ///< a periodic frame not out by then is dropped: the next one is due soon
};

struct OdriveAxisDeviceCounters {
  std::uint64_t commands = 0;         ///< command frames taken
  std::uint64_t rejected = 0;         ///< command frames refused (wrong length, bad value)
  std::uint64_t refused_states = 0;   ///< Set_Axis_State to a state the emulator does not play, or with an error
  std::uint64_t sent = 0;             ///< heartbeats and estimates handed to the bus
  std::uint64_t dropped = 0;          ///< ... and dropped by it
};

class OdriveAxisDevice final : public CanReceiver {
 public:
  /// Subscribes to the axis's command frames; throws std::runtime_error when the bus refuses.
  OdriveAxisDevice(CanBus& bus, const OdriveAxisDeviceParameters& parameters);

  CodecError receive(const CanFrame& frame, double now_s) noexcept override;

  /// Sends the heartbeat and the estimates that are due.
  void tick(double now_s) noexcept;

  /// What the motor should turn at: Input_Vel in closed-loop velocity control, otherwise 0.
  float velocity_setpoint_revps() const noexcept;
  void set_estimates(float pos_estimate_rev, float vel_estimate_revps) noexcept {
    estimates_ = {pos_estimate_rev, vel_estimate_revps};
  }
  const odrive::EncoderEstimates& estimates() const noexcept { return estimates_; }

  /// An axis error as a real axis would raise it: the bits are set and the axis drops to idle.
  void inject_error(std::uint32_t axis_error) noexcept;
  /// A silent axis sends nothing (a cable pulled, the board reset); it still takes commands.
  void set_silent(bool silent) noexcept { silent_ = silent; }

  odrive::AxisState state() const noexcept { return state_; }
  std::uint32_t axis_error() const noexcept { return axis_error_; }
  odrive::ControlMode control_mode() const noexcept { return control_mode_; }
  odrive::InputMode input_mode() const noexcept { return input_mode_; }
  const OdriveAxisDeviceCounters& counters() const noexcept { return counters_; }

 private:
  template <typename Message>
  void send(const Message& message, double now_s) noexcept;
  CodecError apply(const CanFrame& frame) noexcept;
  void request_state(odrive::AxisState requested) noexcept;

  CanBus& bus_;
  OdriveAxisDeviceParameters parameters_;
  PeriodicSchedule heartbeat_;
  PeriodicSchedule estimates_schedule_;
  odrive::AxisState state_ = odrive::AxisState::idle;
  std::uint32_t axis_error_ = 0;
  odrive::ControlMode control_mode_ = odrive::ControlMode::velocity_control;
  odrive::InputMode input_mode_ = odrive::InputMode::passthrough;
  float input_vel_revps_ = 0.0F;
  odrive::EncoderEstimates estimates_;
  bool silent_ = false;
  OdriveAxisDeviceCounters counters_;
};

}  // namespace leash::hal::can::emulator
