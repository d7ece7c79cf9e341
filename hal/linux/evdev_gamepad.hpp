#pragma once
// A gamepad on Linux evdev (/dev/input/eventN) as a hal::Joystick: the onboard runtime's local teaching pad
// (joystick.source: evdev, docs/runtime.md) and the host's pad of remote teaching (leash_telemetry teach,
// docs/telemetry.md). The events are decoded by EvdevDecoder (hal/linux/evdev_decoder.hpp): four axes, eight
// buttons, SYN_DROPPED resynchronised from the device with EVIOCGABS and EVIOCGKEY.
//
// open() opens the device non-blocking and reports why it cannot, as a message (no exception). read() takes
// whatever events are pending and returns the state as of the last complete report, so it never waits. Axis
// ranges come from the device (EVIOCGABS); a stream that is not an evdev device (a pipe or a file of struct
// input_event: tests, recordings, leash_telemetry teach on a FIFO) is refused unless accept_streams, and then
// uses fallback_range. evdev reports changes only: a pad nobody touches is ok, and its stamp is when the state was
// last confirmed (the last read() that found the device healthy). Axes the pad does not have read 0.
//
// Status: ok while the device is open (connected = true). Unplugged (ENODEV), or never opened, it reads ok with
// connected = false and neutral axes, as hal/joystick.hpp says; another read error is a fault keeping the last
// value and stamp. Either way read() opens it again every reopen_after_s (hot-plug), without allocating.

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
  /// Take a pipe or a file of struct input_event; false: "not an input device" (the robot wants a real pad).
  bool accept_streams = false;
  /// How often read() tries to open a device that is closed (unplugged, failed, or never opened).
  double reopen_after_s = 1.0;
};

struct EvdevCounters {
  std::uint64_t events = 0;
  std::uint64_t reports = 0;
  std::uint64_t sync_drops = 0;   ///< SYN_DROPPED: the kernel's buffer overflowed; the state was resynchronised
  std::uint64_t read_errors = 0;
  std::uint64_t opens = 0;        ///< successful opens, the first one included (so reopens are opens - 1)
};

class EvdevGamepad final : public Joystick {
 public:
  /// Does not open the device: open() does, and read() does every reopen_after_s. The clock stamps the samples
  /// and must outlive the gamepad.
  EvdevGamepad(std::string path, const Clock& clock, const EvdevParameters& parameters = {});
  ~EvdevGamepad() override;
  EvdevGamepad(const EvdevGamepad&) = delete;
  EvdevGamepad& operator=(const EvdevGamepad&) = delete;

  /// Opens the device (again, if it is open). Empty on success, else "joystick PATH: why" (no such device, the
  /// system's reason, not an input device, has no turn axis).
  std::string open();
  Sample<JoystickState> read() noexcept override;

  bool is_open() const { return fd_ >= 0; }
  /// True for an evdev device (EVIOCGVERSION answers): its axis ranges come from it. False for a pipe or a file,
  /// where fallback_range applies.
  bool is_evdev_device() const { return is_device_; }
  const EvdevDecoder& decoder() const { return decoder_; }
  EvdevCounters counters() const;

 private:
  enum class OpenFailure : std::uint8_t { none, missing, system, not_input, no_turn_axis };

  OpenFailure open_device() noexcept;
  void close_device() noexcept;
  void resync() noexcept;
  /// What a closed device reads: neutral and unplugged, or the last value as a fault after a read error.
  Sample<JoystickState> closed_sample(double now_s) const noexcept;

  std::string path_;
  const Clock& clock_;
  EvdevParameters parameters_;
  EvdevDecoder decoder_;
  int fd_ = -1;
  int open_errno_ = 0;   ///< errno of the last failed open, for open()'s message
  bool is_device_ = false;
  bool failed_ = false;  ///< closed after a read error other than ENODEV: reads fault until it opens again
  double closed_at_s_ = 0.0;
  /// A partial struct input_event from a previous read (pipes may split one).
  unsigned char partial_[sizeof(input_event)] = {};
  std::size_t partial_bytes_ = 0;
  std::uint64_t events_ = 0;
  std::uint64_t read_errors_ = 0;
  std::uint64_t opens_ = 0;
  Sample<JoystickState> last_{};
};

}  // namespace leash::hal
