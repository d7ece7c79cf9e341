#pragma once
// A stream of Linux evdev events (struct input_event, <linux/input.h>) that is not a device, to a JoystickState:
// a pipe, a FIFO or a recording (EvdevGamepad with accept_streams: tests, leash_telemetry teach on a FIFO).
// A device is read through libevdev, which cannot read a stream (it asks the device for its description); both
// share the mapping and scale_axis. Pure: no file, no ioctl, so it is tested on event structs.
//
// Events between two SYN_REPORTs form one report and take effect together at the SYN_REPORT, as the kernel means
// them. After SYN_DROPPED events were lost: everything up to the next SYN_REPORT is discarded, and the state stays
// as of the last whole report until reports change it (a stream has no device to resynchronise from).

#include <linux/input.h>

#include <array>
#include <cstdint>

#include "firmware/io/device_values.hpp"

namespace leash::hal {

/// The range an absolute axis reports (struct input_absinfo's minimum, maximum and flat).
struct AbsRange {
  std::int32_t minimum = -32768;
  std::int32_t maximum = 32767;
  /// Values within flat of the centre read 0: the stick's own rest noise (the controller has its dead zone too).
  std::int32_t flat = 0;
};

struct EvdevAxis {
  std::uint16_t code = ABS_X;
  /// evdev's axes grow right and down; the robot's turn axis is positive to the left (counter-clockwise).
  bool inverted = true;
};

struct EvdevMapping {
  /// JoystickState axis i comes from axes[i]: left stick x (turn), left stick y, right stick x, right stick y.
  std::array<EvdevAxis, JoystickState::kAxisCount> axes{{{ABS_X, true}, {ABS_Y, true}, {ABS_RX, true},
                                                          {ABS_RY, true}}};
  /// Button bit i comes from key code buttons[i]. The teaching buttons are bits 0-2 (firmware/control/teaching.hpp:
  /// close on a small object, close on a big one, open): the pad's south, east and north buttons.
  std::array<std::uint16_t, 8> buttons{{BTN_SOUTH, BTN_EAST, BTN_NORTH, BTN_WEST, BTN_TL, BTN_TR, BTN_SELECT,
                                        BTN_START}};
};

/// `value` in `range` scaled to [-1, 1] (clamped; 0 within flat of the centre; 0 for an empty range).
float scale_axis(std::int32_t value, const AbsRange& range, bool inverted);

class EvdevDecoder {
 public:
  explicit EvdevDecoder(const EvdevMapping& mapping = {});

  const EvdevMapping& mapping() const { return mapping_; }
  void set_range(int axis, const AbsRange& range) { ranges_[static_cast<std::size_t>(axis)] = range; }
  const AbsRange& range(int axis) const { return ranges_[static_cast<std::size_t>(axis)]; }

  /// Takes one event; true when it was a SYN_REPORT that completed a report (state() changed or not).
  /// Returns false after SYN_DROPPED until the report it spoiled has ended.
  bool apply(const input_event& event);

  /// Forgets the state and any report in progress (a new stream starts: the device was opened again); keeps the
  /// mapping, the ranges and the counters.
  void reset();

  /// The axes and buttons as of the last completed report; connected is left to the caller.
  const JoystickState& state() const { return state_; }
  std::uint64_t reports() const { return reports_; }
  std::uint64_t drops() const { return drops_; }

 private:
  EvdevMapping mapping_;
  std::array<AbsRange, JoystickState::kAxisCount> ranges_{};
  JoystickState state_{};
  JoystickState pending_{};
  bool discarding_ = false;
  std::uint64_t reports_ = 0;
  std::uint64_t drops_ = 0;
};

}  // namespace leash::hal
