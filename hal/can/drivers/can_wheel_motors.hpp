#pragma once
// The two wheel motors on two ODrive axes (CAN Simple): closed-loop velocity control while commanded, idle (or
// Estop) on a safety stop, errors watched in the heartbeat and cleared on request.

#include <array>
#include <cstdint>

#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"
#include "hal/can/codec/node_ids.hpp"
#include "hal/can/codec/odrive_messages.hpp"
#include "hal/can/drivers/odrive_axis.hpp"
#include "hal/can/transport/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/wheel_motors.hpp"

namespace leash::hal::can {

struct CanWheelMotorsParameters {
  std::uint8_t left_node_id = CanNodeIds{}.left_axis;    ///< 0
  std::uint8_t right_node_id = CanNodeIds{}.right_axis;  ///< 1
  /// ODrive counts motor turns; a gearbox makes several per wheel turn. 1: direct drive.
  float motor_turns_per_wheel_turn = 1.0F;
  /// +1 or -1 per WheelSide: -1 for a motor mounted mirrored, so positive still drives forward.
  std::array<float, 2> direction{1.0F, 1.0F};
  /// On stop(): false sends Set_Axis_State(idle), the axis coasts and re-arms at once; true sends Estop, which
  /// disarms it with ESTOP_REQUESTED until the next command() clears the error.
  bool estop_on_stop = false;
  odrive::InputMode input_mode = odrive::InputMode::passthrough;  ///< ODrive's own ramp stays off: leash plans speed
  /// Heartbeat and estimates go stale after this many of their periods (100 ms and 10 ms).
  double stale_after_periods = 2.0;
  double tx_deadline_s = 0.02;  ///< a command not on the wire by then is dropped: the next step sends anew
  /// While an axis's heartbeat shows another state than wanted (and no error), the request is sent again this often.
  double state_retry_s = 0.2;
};

class CanWheelMotors final : public WheelMotors {
 public:
  /// Subscribes to both axes' frames; bus and clock (the clock of the bus's poll()) must outlive it.
  CanWheelMotors(CanBus& bus, const Clock& clock, const CanWheelMotorsParameters& parameters = {});

  /// Puts both axes in closed-loop velocity control (Set_Controller_Mode, Set_Axis_State) and sends zero speed.
  void start() noexcept { command(0.0F, 0.0F); }
  /// Set_Input_Vel to both axes; first arms them (after construction or a stop()), and asks again for closed-loop
  /// control while a heartbeat shows an axis idle without an error. A speed that is not finite drops the command.
  void command(float left_radps, float right_radps) noexcept override;
  /// Zero speed to both axes and, once per stop, Set_Axis_State(idle) or Estop.
  void stop() noexcept override;
  /// Clear_Errors to both axes; a wanted closed loop is asked for again once the heartbeats show no error.
  void clear_errors() noexcept;
  /// Positions and speeds of both wheels from each axis's last estimate while it had no error; the status is fault
  /// while the bus is off, else the worse axis's (fault before stale before out_of_range); the stamp is the older
  /// estimate's.
  Sample<WheelState> read() noexcept override;

  const OdriveAxis& axis(WheelSide side) const noexcept { return axes_[static_cast<std::size_t>(side)]; }
  std::uint64_t stops() const noexcept { return stops_; }
  std::uint64_t dropped_commands() const noexcept { return dropped_commands_; }

 private:
  float to_revps(WheelSide side, float radps) const noexcept;
  float to_rad(WheelSide side, float rev) const noexcept;
  void request_state(odrive::AxisState wanted, double now_s) noexcept;
  void retry_state(double now_s) noexcept;

  const CanBus& bus_;
  const Clock& clock_;
  CanWheelMotorsParameters parameters_;
  std::array<OdriveAxis, 2> axes_;
  odrive::AxisState wanted_ = odrive::AxisState::undefined;  ///< nothing asked yet
  double last_request_s_ = 0.0;
  std::uint64_t stops_ = 0;
  std::uint64_t dropped_commands_ = 0;
};

}  // namespace leash::hal::can
