#pragma once
// A gamepad on Linux evdev (/dev/input/eventN) as a hal::Joystick: the host's teaching pad for remote teaching
// (host/tools/telemetry, docs/telemetry.md) and the onboard runtime's local teaching joystick.
//
// The device is opened non-blocking; read() takes whatever events are pending and returns the state as of the
// last complete report, so it never waits. Axis ranges come from the device (EVIOCGABS); a stream that is not an
// evdev device (a pipe or a file of struct input_event, for tests and recordings) uses EvdevParameters's
// fallback_range. evdev reports changes only: a pad nobody touches is ok, and its stamp is when the state was
// last confirmed (the last read() that found the device healthy). Axes the pad does not have read 0.
//
// Status: ok while the device is open (connected = true); unplugged (ENODEV) reads ok with connected = false and
// neutral axes, as hal/joystick.hpp says; another read error is a fault keeping the last value.

#include <cstdint>
#include <string>

#include "firmware/io/sample.hpp"
#include "hal/clock.hpp"
#include "hal/joystick.hpp"
#include "hal/linux/evdev_decoder.hpp"

namespace leash::hal {

struct EvdevParameters {
  EvdevMapping mapping;
  /// Range of every axis when the stream is not an evdev device (EVIOCGABS fails): a 16-bit signed axis.
  AbsRange fallback_range;
};

struct EvdevCounters {
  std::uint64_t events = 0;
  std::uint64_t reports = 0;
  std::uint64_t sync_drops = 0;   ///< SYN_DROPPED: the kernel's buffer overflowed; the state was resynchronised
  std::uint64_t read_errors = 0;
};

class EvdevGamepad final : public Joystick {
 public:
  /// Opens `path`. Throws std::runtime_error naming the path and the reason when it cannot be opened.
  EvdevGamepad(const std::string& path, const Clock& clock, const EvdevParameters& parameters = {});
  ~EvdevGamepad() override;
  EvdevGamepad(const EvdevGamepad&) = delete;
  EvdevGamepad& operator=(const EvdevGamepad&) = delete;

  Sample<JoystickState> read() noexcept override;

  /// True for an evdev device (EVIOCGVERSION answers): its axis ranges come from it. False for a pipe or a file,
  /// where fallback_range applies.
  bool is_evdev_device() const { return is_device_; }
  const EvdevDecoder& decoder() const { return decoder_; }
  EvdevCounters counters() const;

 private:
  void resync() noexcept;

  const Clock& clock_;
  EvdevDecoder decoder_;
  int fd_ = -1;
  bool is_device_ = false;
  bool unplugged_ = false;
  bool failed_ = false;
  /// A partial struct input_event from a previous read (pipes may split one).
  unsigned char partial_[sizeof(input_event)] = {};
  std::size_t partial_bytes_ = 0;
  std::uint64_t events_ = 0;
  std::uint64_t read_errors_ = 0;
  Sample<JoystickState> last_{};
};

}  // namespace leash::hal
