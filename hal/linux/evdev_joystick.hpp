#pragma once
// hal::Joystick on a Linux input device (evdev, /dev/input/eventN): a host gamepad as the teacher's joystick where
// the robot has none on its IO node. read() drains the device's events without waiting (O_NONBLOCK) and returns
// the state they leave.
//
// Mapping: one absolute axis (turn_axis_code, ABS_X by default) scaled from the device's own range (EVIOCGABS) to
// [-1, 1], with the device's flat zone reading 0; invert_turn because a stick pushed left reads negative while
// kTurnAxis positive turns the robot counter-clockwise (left). Up to three keys become buttons 0, 1, 2
// (TeachingParameters' close small, close big, open).
//
// Status: ok while the device is open (a pad reports changes only, so its state holds until the next event); an
// unplugged pad (ENODEV) reads ok with connected = false, as hal/joystick.hpp asks; after another read error it
// reads fault. Either way it is opened again every reopen_after_s.

#include <array>
#include <cstdint>
#include <string>

#include <linux/input.h>

#include "firmware/io/device_values.hpp"
#include "hal/clock.hpp"
#include "hal/joystick.hpp"

namespace leash::hal {

struct EvdevJoystickParameters {
  int turn_axis_code = ABS_X;
  bool invert_turn = true;
  /// Key codes of buttons 0, 1, 2; the defaults are a pad's A, B and X (BTN_SOUTH, BTN_EAST, BTN_WEST).
  std::array<int, 3> button_codes{BTN_SOUTH, BTN_EAST, BTN_WEST};
  double reopen_after_s = 1.0;
};

/// The pure half: events in, JoystickState out. The axis range is the device's (struct input_absinfo).
class EvdevDecoder {
 public:
  EvdevDecoder(const EvdevJoystickParameters& parameters, const input_absinfo& turn_range);

  void apply(const input_event& event) noexcept;
  /// The axes and buttons so far (connected is the caller's to set).
  const JoystickState& state() const noexcept { return state_; }

 private:
  EvdevJoystickParameters parameters_;
  input_absinfo range_;
  JoystickState state_;
};

class EvdevJoystick final : public Joystick {
 public:
  /// The clock stamps the samples and must outlive the joystick.
  EvdevJoystick(std::string device, const Clock& clock, const EvdevJoystickParameters& parameters = {});
  ~EvdevJoystick() override;
  EvdevJoystick(const EvdevJoystick&) = delete;
  EvdevJoystick& operator=(const EvdevJoystick&) = delete;

  /// Opens the device and reads its axis range. Empty on success, else "joystick DEVICE: why" (no such device,
  /// not an input device, no such axis).
  std::string open();
  Sample<JoystickState> read() noexcept override;

 private:
  std::string try_open();
  void close_device() noexcept;

  std::string device_;
  const Clock& clock_;
  EvdevJoystickParameters parameters_;
  int descriptor_ = -1;
  EvdevDecoder decoder_;
  double closed_at_s_ = 0.0;
  SampleStatus closed_status_ = SampleStatus::ok;  ///< what a closed device reads: ok (unplugged) or fault
};

}  // namespace leash::hal
