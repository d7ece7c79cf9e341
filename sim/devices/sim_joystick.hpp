#pragma once
// The teacher's joystick in the simulator: the simulated teacher sets axes, buttons and whether it holds the pad;
// the controller reads them as it would read the evdev gamepad.

#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"
#include "hal/clock.hpp"
#include "hal/joystick.hpp"

namespace leash::sim {

class SimJoystick final : public hal::Joystick {
 public:
  /// The clock must outlive the joystick. It starts connected and centred: the teacher is at hand but silent.
  explicit SimJoystick(const hal::Clock& clock) : clock_(clock) { state_.connected = true; }

  /// What the teacher does with the pad from now on.
  void set(const JoystickState& state) noexcept { state_ = state; }
  const JoystickState& state() const noexcept { return state_; }

  Sample<JoystickState> read() noexcept override { return {state_, clock_.now_s(), SampleStatus::ok}; }

 private:
  const hal::Clock& clock_;
  JoystickState state_;
};

}  // namespace leash::sim
