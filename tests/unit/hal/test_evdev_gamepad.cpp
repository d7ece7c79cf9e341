// The evdev gamepad (hal/linux/evdev_gamepad.hpp) and its decoder (hal/linux/evdev_decoder.hpp), on event structs
// and on struct input_event written into a pipe or a FIFO: this machine has no /dev/input and no uinput, and a pipe
// is what a device file looks like to read(). The mapping (scaling from the device's range, flat, inversion, the
// buttons), reports and SYN_DROPPED, partial reads, the errors open() names, unplugged and faulty reads, and the
// reopening of a pad that comes back.

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include "hal/linux/evdev_gamepad.hpp"
#include "tests/support/fake_devices.hpp"
#include "tests/unit/memory/temporary_directory.hpp"

using namespace leash;
using namespace leash::hal;

namespace {

input_event event(std::uint16_t type, std::uint16_t code, std::int32_t value) {
  input_event result{};
  result.type = type;
  result.code = code;
  result.value = value;
  return result;
}

input_event report() { return event(EV_SYN, SYN_REPORT, 0); }

/// One event and its report.
void apply_reported(EvdevDecoder& decoder, const input_event& one) {
  decoder.apply(one);
  decoder.apply(report());
}

/// A typical pad's stick: -32768..32767, flat 128.
EvdevDecoder with_stick(const EvdevMapping& mapping = {}) {
  EvdevDecoder decoder(mapping);
  decoder.set_range(JoystickState::kTurnAxis, {-32768, 32767, 128});
  return decoder;
}

EvdevParameters streams(const AbsRange& range = {}) {
  EvdevParameters parameters;
  parameters.accept_streams = true;
  parameters.fallback_range = range;
  return parameters;
}

/// A pipe whose read end the gamepad opens through /proc/self/fd, as it would open /dev/input/eventN.
class EventPipe {
 public:
  EventPipe() {
    REQUIRE(::pipe2(fds_, O_CLOEXEC) == 0);
  }
  ~EventPipe() {
    ::close(fds_[0]);
    if (fds_[1] >= 0) ::close(fds_[1]);
  }
  std::string path() const { return "/proc/self/fd/" + std::to_string(fds_[0]); }
  void write(const std::vector<input_event>& events) const { write_bytes(events.data(), events.size() * sizeof(input_event)); }
  void write_bytes(const void* bytes, std::size_t count) const {
    REQUIRE(::write(fds_[1], bytes, count) == static_cast<ssize_t>(count));
  }

 private:
  int fds_[2] = {-1, -1};
};

}  // namespace

TEST_CASE("Axes scale from the absinfo range to -1..1, inverted, clamped, with the flat at the centre") {
  const AbsRange pad{0, 255, 4};
  CHECK(scale_axis(0, pad, false) == -1.0F);
  CHECK(scale_axis(255, pad, false) == 1.0F);
  CHECK(scale_axis(0, pad, true) == 1.0F);
  CHECK(scale_axis(129, pad, false) == 0.0F);  // 1.5 from the centre 127.5: within the flat
  CHECK(scale_axis(191, pad, false) == Approx(2.0 * 63.5 / 255.0));
  CHECK(scale_axis(400, pad, false) == 1.0F);
  CHECK(scale_axis(5, AbsRange{5, 5, 0}, false) == 0.0F);  // an empty range reads neutral, not NaN
}

TEST_CASE("The stick pushed left turns counter-clockwise, scaled to the device's range") {
  EvdevDecoder decoder = with_stick();
  apply_reported(decoder, event(EV_ABS, ABS_X, -32768));
  CHECK(decoder.state().axes[JoystickState::kTurnAxis] == Approx(1.0F));
  apply_reported(decoder, event(EV_ABS, ABS_X, 32767));
  CHECK(decoder.state().axes[JoystickState::kTurnAxis] == Approx(-1.0F));
  apply_reported(decoder, event(EV_ABS, ABS_X, -16384));
  CHECK(decoder.state().axes[JoystickState::kTurnAxis] == Approx(0.5F).margin(1e-4));
}

TEST_CASE("Inside the flat zone the axis reads 0, and without inversion right is positive") {
  EvdevDecoder decoder = with_stick();
  apply_reported(decoder, event(EV_ABS, ABS_X, 100));
  CHECK(decoder.state().axes[JoystickState::kTurnAxis] == 0.0F);
  EvdevMapping plain;
  plain.axes[JoystickState::kTurnAxis] = {ABS_Z, false};
  EvdevDecoder other_axis = with_stick(plain);
  apply_reported(other_axis, event(EV_ABS, ABS_X, 32767));  // not its turn axis
  CHECK(other_axis.state().axes[JoystickState::kTurnAxis] == 0.0F);
  apply_reported(other_axis, event(EV_ABS, ABS_Z, 32767));
  CHECK(other_axis.state().axes[JoystickState::kTurnAxis] == Approx(1.0F));
}

TEST_CASE("The teaching keys set and clear buttons 0, 1 and 2, unmapped keys are ignored") {
  EvdevDecoder decoder = with_stick();
  apply_reported(decoder, event(EV_KEY, BTN_EAST, 1));
  CHECK(decoder.state().buttons == 0b010U);
  apply_reported(decoder, event(EV_KEY, BTN_NORTH, 1));
  CHECK(decoder.state().buttons == 0b110U);
  apply_reported(decoder, event(EV_KEY, KEY_A, 1));
  CHECK(decoder.state().buttons == 0b110U);
  apply_reported(decoder, event(EV_KEY, BTN_EAST, 0));
  CHECK(decoder.state().buttons == 0b100U);
  apply_reported(decoder, event(EV_KEY, BTN_SOUTH, 2));  // auto-repeat still means held
  CHECK(decoder.state().buttons == 0b101U);
  CHECK(decoder.state().pressed(0));
  apply_reported(decoder, event(EV_KEY, BTN_START, 1));  // the last of the eight buttons
  CHECK(decoder.state().buttons == 0b10000101U);
}

TEST_CASE("Events take effect at SYN_REPORT and buttons become bits") {
  EvdevDecoder decoder;
  decoder.set_range(0, {-100, 100, 0});
  CHECK_FALSE(decoder.apply(event(EV_ABS, ABS_X, -100)));
  CHECK_FALSE(decoder.apply(event(EV_KEY, BTN_EAST, 1)));
  CHECK(decoder.state().axes[0] == 0.0F);  // not yet reported
  CHECK(decoder.apply(report()));
  CHECK(decoder.state().axes[0] == 1.0F);  // full left turns counter-clockwise
  CHECK(decoder.state().buttons == 0b10U);
  decoder.apply(event(EV_KEY, BTN_EAST, 2));  // autorepeat: still pressed
  decoder.apply(event(EV_KEY, BTN_SOUTH, 1));
  decoder.apply(event(EV_KEY, KEY_A, 1));    // not mapped
  decoder.apply(report());
  CHECK(decoder.state().buttons == 0b11U);
}

TEST_CASE("After SYN_DROPPED the spoiled report is discarded and the next one taken") {
  EvdevDecoder decoder;
  decoder.set_range(0, {-100, 100, 0});
  decoder.apply(event(EV_ABS, ABS_X, 100));
  decoder.apply(report());
  decoder.apply(event(EV_SYN, SYN_DROPPED, 0));
  decoder.apply(event(EV_ABS, ABS_X, 0));
  CHECK_FALSE(decoder.apply(report()));
  CHECK(decoder.state().axes[0] == -1.0F);
  CHECK(decoder.drops() == 1);
  decoder.apply(event(EV_ABS, ABS_X, 50));
  decoder.apply(event(EV_KEY, BTN_NORTH, 1));
  CHECK(decoder.apply(report()));
  CHECK(decoder.state().axes[0] == -0.5F);
  CHECK(decoder.state().buttons == 0b100U);
}

TEST_CASE("A reset forgets the state and the spoiled report but keeps the ranges and counters") {
  EvdevDecoder decoder;
  decoder.set_range(0, {-100, 100, 0});
  apply_reported(decoder, event(EV_ABS, ABS_X, 100));
  decoder.apply(event(EV_SYN, SYN_DROPPED, 0));
  decoder.reset();
  CHECK(decoder.state().axes[0] == 0.0F);
  CHECK(decoder.reports() == 1);
  CHECK(decoder.drops() == 1);
  apply_reported(decoder, event(EV_ABS, ABS_X, 50));  // taken at once: no longer discarding
  CHECK(decoder.state().axes[0] == -0.5F);
  CHECK(decoder.range(0).maximum == 100);
}

TEST_CASE("The gamepad reads events from a pipe without waiting, also events split across reads") {
  const test::FakeClock clock;
  EventPipe pipe;
  EvdevGamepad pad(pipe.path(), clock, streams({0, 1000, 0}));
  REQUIRE(pad.open().empty());
  CHECK_FALSE(pad.is_evdev_device());

  Sample<JoystickState> sample = pad.read();  // nothing written: no wait, neutral, connected
  CHECK(sample.ok());
  CHECK(sample.value.connected);
  CHECK(sample.value.axes[0] == 0.0F);

  pipe.write({event(EV_ABS, ABS_X, 0), event(EV_ABS, ABS_RY, 750), event(EV_KEY, BTN_NORTH, 1), report()});
  sample = pad.read();
  CHECK(sample.value.axes[0] == 1.0F);
  CHECK(sample.value.axes[3] == -0.5F);
  CHECK(sample.value.buttons == 0b100U);

  // One event in two writes, with a report after it: the half is kept until the rest arrives.
  const std::vector<input_event> events{event(EV_ABS, ABS_X, 1000), report()};
  const auto* bytes = reinterpret_cast<const unsigned char*>(events.data());
  pipe.write_bytes(bytes, 10);
  CHECK(pad.read().value.axes[0] == 1.0F);
  pipe.write_bytes(bytes + 10, 2 * sizeof(input_event) - 10);
  CHECK(pad.read().value.axes[0] == -1.0F);
  CHECK(pad.counters().events == 6);
  CHECK(pad.counters().reports == 2);
  CHECK(pad.counters().opens == 1);
}

TEST_CASE("A missing or wrong joystick device is a clear error, and reads unplugged") {
  test::FakeClock clock;
  clock.time_s = 5.0;
  EvdevGamepad missing("/dev/input/event-leash-missing", clock);
  CHECK(missing.open() == "joystick /dev/input/event-leash-missing: no such device");
  const Sample<JoystickState> sample = missing.read();
  CHECK(sample.status == SampleStatus::ok);
  CHECK_FALSE(sample.value.connected);
  CHECK(sample.stamp_s == 5.0);
  EvdevGamepad not_input("/dev/null", clock);
  CHECK(not_input.open() == "joystick /dev/null: not an input device");
  EventPipe pipe;  // a stream is not a pad unless streams are accepted
  EvdevGamepad stream(pipe.path(), clock);
  CHECK(stream.open() == "joystick " + pipe.path() + ": not an input device");
  CHECK_FALSE(stream.is_open());
}

TEST_CASE("A pad that is not there is looked for every reopen_after_s and read once it appears") {
  test::FakeClock clock;
  test::TemporaryDirectory directory;
  const std::string path = (directory / "pad").string();
  EvdevParameters parameters = streams({0, 1000, 0});
  parameters.reopen_after_s = 1.0;
  EvdevGamepad pad(path, clock, parameters);
  CHECK(pad.open() == "joystick " + path + ": no such device");
  REQUIRE(::mkfifo(path.c_str(), 0600) == 0);
  clock.time_s = 0.9;
  CHECK_FALSE(pad.read().value.connected);  // not looked for again yet
  CHECK(pad.counters().opens == 0);
  clock.time_s = 1.0;
  Sample<JoystickState> sample = pad.read();
  CHECK(sample.ok());
  CHECK(sample.value.connected);
  CHECK(sample.stamp_s == 1.0);
  CHECK(pad.counters().opens == 1);
  const int writer = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  REQUIRE(writer >= 0);
  const std::vector<input_event> events{event(EV_ABS, ABS_X, 0), event(EV_KEY, BTN_SOUTH, 1), report()};
  const auto size = static_cast<ssize_t>(events.size() * sizeof(input_event));
  REQUIRE(::write(writer, events.data(), static_cast<std::size_t>(size)) == size);
  sample = pad.read();
  CHECK(sample.value.axes[JoystickState::kTurnAxis] == 1.0F);
  CHECK(sample.value.buttons == 0b1U);
  ::close(writer);
}

TEST_CASE("A read error is a fault until the device opens again, and the open is retried") {
  test::FakeClock clock;
  test::TemporaryDirectory directory;  // a directory opens, but read() on it fails (EISDIR)
  EvdevGamepad pad(directory.path().string(), clock, streams());
  REQUIRE(pad.open().empty());
  clock.time_s = 0.5;
  Sample<JoystickState> sample = pad.read();
  CHECK(sample.status == SampleStatus::fault);
  CHECK_FALSE(sample.value.connected);
  CHECK(sample.stamp_s == 0.0);  // no good value yet: the fault keeps the initial one
  CHECK_FALSE(pad.is_open());
  CHECK(pad.counters().read_errors == 1);
  clock.time_s = 1.0;
  CHECK(pad.read().status == SampleStatus::fault);  // closed: not retried within reopen_after_s
  CHECK(pad.counters().opens == 1);
  clock.time_s = 1.5;
  CHECK(pad.read().status == SampleStatus::fault);  // opened again, failed again
  CHECK(pad.counters().opens == 2);
  CHECK(pad.counters().read_errors == 2);
}
