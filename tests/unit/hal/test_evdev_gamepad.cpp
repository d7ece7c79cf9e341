// The evdev gamepad (hal/linux/evdev_gamepad.hpp) on struct input_event written into a pipe: the machine has no
// gamepad, and a pipe is what a device file looks like to read().

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <string>
#include <vector>

#include "hal/linux/evdev_gamepad.hpp"
#include "tests/support/fake_devices.hpp"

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

TEST_CASE("After SYN_DROPPED the spoiled report is discarded until a resync") {
  EvdevDecoder decoder;
  decoder.set_range(0, {-100, 100, 0});
  decoder.apply(event(EV_ABS, ABS_X, 100));
  decoder.apply(report());
  decoder.apply(event(EV_SYN, SYN_DROPPED, 0));
  decoder.apply(event(EV_ABS, ABS_X, 0));
  CHECK_FALSE(decoder.apply(report()));
  CHECK(decoder.state().axes[0] == -1.0F);
  CHECK(decoder.needs_resync());
  CHECK(decoder.drops() == 1);
  decoder.resync({50, 0, 0, 0}, 0b100U);
  CHECK(decoder.state().axes[0] == -0.5F);
  CHECK(decoder.state().buttons == 0b100U);
  CHECK_FALSE(decoder.needs_resync());
}

TEST_CASE("The gamepad reads events from a pipe without waiting, also events split across reads") {
  const test::FakeClock clock;
  EventPipe pipe;
  EvdevParameters parameters;
  parameters.fallback_range = {0, 1000, 0};
  EvdevGamepad pad(pipe.path(), clock, parameters);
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
}

TEST_CASE("A missing gamepad is an error naming the device") {
  const test::FakeClock clock;
  CHECK_THROWS_WITH(EvdevGamepad("/dev/input/leash-no-such-pad", clock),
                    "cannot open the gamepad /dev/input/leash-no-such-pad: No such file or directory");
}
