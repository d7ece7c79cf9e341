#pragma once
// A gamepad on Linux evdev (/dev/input/eventN) as a hal::Joystick: the onboard runtime's local teaching pad
// (joystick.source: evdev, docs/runtime.md) and the host's pad of remote teaching (leash_telemetry teach,
// docs/telemetry.md). Four axes and eight buttons (EvdevMapping, hal/linux/evdev_decoder.hpp).
//
// A device is read through libevdev (Debian's libevdev2): it keeps the device's state, and after SYN_DROPPED (the
// kernel's buffer overflowed) it resynchronises that state from the device itself. Axis ranges come from the
// device's absinfo. A stream that is not a device (a pipe or a file of struct input_event: tests, recordings,
// leash_telemetry teach on a FIFO) is refused unless accept_streams; libevdev cannot read one, so EvdevDecoder
// decodes it, with fallback_range.
//
// open() opens the device non-blocking and reports why it cannot, as a message (no exception). read() takes
// whatever events are pending and returns the state as of the last complete report, so it never waits. evdev
// reports changes only: a pad nobody touches is ok, and its stamp is when the state was last confirmed (the last
// read() that found the device healthy). Axes the pad does not have read 0.
//
// Status: ok while the device is open (connected = true). Unplugged (ENODEV), or never opened, it reads ok with
// connected = false and neutral axes, as hal/joystick.hpp says; another read error is a fault keeping the last
// value and stamp. Either way read() opens it again every reopen_after_s (hot-plug). A try that finds no device
// allocates nothing; a device found allocates libevdev's copy of its description, once per plug-in.

#include <cstdint>
#include <string>

#include "firmware/io/sample.hpp"
#include "hal/clock.hpp"
#include "hal/joystick.hpp"
#include "hal/linux/evdev_decoder.hpp"

struct libevdev;

namespace leash::hal {

struct EvdevParameters {
  EvdevMapping mapping;
  /// Range of every axis when the stream is not an evdev device (it reports none): a 16-bit signed axis.
  AbsRange fallback_range;
  /// Take a pipe or a file of struct input_event; false: "not an input device" (the robot wants a real pad).
  bool accept_streams = false;
  /// How often read() tries to open a device that is closed (unplugged, failed, or never opened).
  double reopen_after_s = 1.0;
};

struct EvdevCounters {
  std::uint64_t events = 0;
  std::uint64_t reports = 0;
  /// SYN_DROPPED: events were lost (a device's state was then resynchronised by libevdev)
  std::uint64_t sync_drops = 0;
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
  /// True for an evdev device (EVIOCGVERSION answers), read through libevdev with the ranges it reports. False for
  /// a pipe or a file, decoded by decoder() with fallback_range.
  bool is_evdev_device() const { return device_ != nullptr; }
  const EvdevDecoder& decoder() const { return decoder_; }
  EvdevCounters counters() const;

 private:
  enum class OpenFailure : std::uint8_t { none, missing, system, not_input, no_turn_axis };

  OpenFailure open_device() noexcept;
  /// Takes the device's pending events through libevdev; false when reading failed (the device is then closed).
  bool drain_device(double now_s) noexcept;
  /// Takes the stream's pending bytes through the decoder; false when reading failed (closed, as above).
  bool drain_stream(double now_s) noexcept;
  /// After a read error: ENODEV is an unplugged pad, anything else a fault.
  void read_failed(int error, double now_s) noexcept;
  /// The mapped axes and buttons as libevdev holds them now.
  JoystickState device_state() const noexcept;
  void close_device() noexcept;
  /// What a closed device reads: neutral and unplugged, or the last value as a fault after a read error.
  Sample<JoystickState> closed_sample(double now_s) const noexcept;

  std::string path_;
  const Clock& clock_;
  EvdevParameters parameters_;
  EvdevDecoder decoder_;
  int fd_ = -1;
  libevdev* device_ = nullptr;  ///< set for a device, not for a stream
  int open_errno_ = 0;   ///< errno of the last failed open, for open()'s message
  bool failed_ = false;  ///< closed after a read error other than ENODEV: reads fault until it opens again
  double closed_at_s_ = 0.0;
  /// A partial struct input_event from a previous read (pipes may split one).
  unsigned char partial_[sizeof(input_event)] = {};
  std::size_t partial_bytes_ = 0;
  std::uint64_t events_ = 0;
  std::uint64_t device_reports_ = 0;     ///< SYN_REPORTs read from a device
  std::uint64_t device_sync_drops_ = 0;  ///< SYN_DROPPEDs read from a device
  std::uint64_t read_errors_ = 0;
  std::uint64_t opens_ = 0;
  Sample<JoystickState> last_{};
};

}  // namespace leash::hal
