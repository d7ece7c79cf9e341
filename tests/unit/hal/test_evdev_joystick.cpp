// A host gamepad as the teacher's joystick (hal/linux/evdev_joystick.hpp), on synthetic input events (this machine
// has no /dev/input and no uinput): the turn axis scaled from the device's range, its flat zone, the inversion
// (stick left turns counter-clockwise), the three buttons; and a missing or wrong device is a clear error.
#include <catch2/catch.hpp>

#include "hal/linux/evdev_joystick.hpp"
#include "tests/support/fake_devices.hpp"

using namespace leash;

namespace {

input_event event(int type, int code, int value) {
  input_event result{};
  result.type = static_cast<std::uint16_t>(type);
  result.code = static_cast<std::uint16_t>(code);
  result.value = value;
  return result;
}

/// A typical pad's stick: -32768..32767, flat 128.
input_absinfo stick() {
  input_absinfo range{};
  range.minimum = -32768;
  range.maximum = 32767;
  range.flat = 128;
  return range;
}

}  // namespace

TEST_CASE("The stick pushed left turns counter-clockwise, scaled to the device's range") {
  hal::EvdevDecoder decoder({}, stick());
  decoder.apply(event(EV_ABS, ABS_X, -32768));
  CHECK(decoder.state().axes[JoystickState::kTurnAxis] == Approx(1.0F));
  decoder.apply(event(EV_ABS, ABS_X, 32767));
  CHECK(decoder.state().axes[JoystickState::kTurnAxis] == Approx(-1.0F));
  decoder.apply(event(EV_ABS, ABS_X, -16384));
  CHECK(decoder.state().axes[JoystickState::kTurnAxis] == Approx(0.5F).margin(1e-4));
}

TEST_CASE("Inside the flat zone the axis reads 0, and without inversion right is positive") {
  hal::EvdevDecoder decoder({}, stick());
  decoder.apply(event(EV_ABS, ABS_X, 100));
  CHECK(decoder.state().axes[JoystickState::kTurnAxis] == 0.0F);
  hal::EvdevJoystickParameters plain;
  plain.invert_turn = false;
  plain.turn_axis_code = ABS_RX;
  hal::EvdevDecoder right_stick(plain, stick());
  right_stick.apply(event(EV_ABS, ABS_X, 32767));  // not its axis
  CHECK(right_stick.state().axes[JoystickState::kTurnAxis] == 0.0F);
  right_stick.apply(event(EV_ABS, ABS_RX, 32767));
  CHECK(right_stick.state().axes[JoystickState::kTurnAxis] == Approx(1.0F));
}

TEST_CASE("The three keys set and clear buttons 0, 1 and 2, other keys are ignored") {
  hal::EvdevDecoder decoder({}, stick());
  decoder.apply(event(EV_KEY, BTN_EAST, 1));
  CHECK(decoder.state().buttons == 0b010U);
  decoder.apply(event(EV_KEY, BTN_WEST, 1));
  CHECK(decoder.state().buttons == 0b110U);
  decoder.apply(event(EV_KEY, BTN_START, 1));
  CHECK(decoder.state().buttons == 0b110U);
  decoder.apply(event(EV_KEY, BTN_EAST, 0));
  CHECK(decoder.state().buttons == 0b100U);
  decoder.apply(event(EV_KEY, BTN_SOUTH, 2));  // auto-repeat still means held
  CHECK(decoder.state().buttons == 0b101U);
  CHECK(decoder.state().pressed(0));
}

TEST_CASE("A missing or wrong joystick device is a clear error, and reads unplugged") {
  test::FakeClock clock;
  clock.time_s = 5.0;
  hal::EvdevJoystick missing("/dev/input/event-leash-missing", clock);
  CHECK(missing.open() == "joystick /dev/input/event-leash-missing: no such device");
  const Sample<JoystickState> sample = missing.read();
  CHECK(sample.status == SampleStatus::ok);
  CHECK_FALSE(sample.value.connected);
  CHECK(sample.stamp_s == 5.0);
  hal::EvdevJoystick not_input("/dev/null", clock);
  CHECK(not_input.open() == "joystick /dev/null: not an input device");
}
