// EvdevGamepad on a real kernel input device: a gamepad made through uinput (libevdev's uinput half) in the VM,
// whose Debian kernel has the evdev and uinput modules this machine's kernel lacks. Checks the ranges read from
// the device, a report read as it was written, the state after the kernel dropped events (SYN_DROPPED,
// resynchronised by libevdev from the device), an unplugged pad, and a device without the turn axis.

#include <libevdev/libevdev-uinput.h>
#include <libevdev/libevdev.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <initializer_list>
#include <string>

#include "hal/linux/evdev_gamepad.hpp"
#include "tests/support/fake_devices.hpp"

namespace {

using leash::hal::EvdevGamepad;
using leash::JoystickState;

struct Event {
  unsigned int type;
  unsigned int code;
  int value;
};

/// A pad in the kernel for as long as it lives: axes in [-100, 100] with a flat of 5, three buttons, or only
/// buttons.
class VirtualPad {
 public:
  explicit VirtualPad(bool with_axes = true) {
    description_ = libevdev_new();
    libevdev_set_name(description_, "leash test pad");
    libevdev_enable_event_type(description_, EV_KEY);
    for (const unsigned int key : {BTN_SOUTH, BTN_EAST, BTN_NORTH}) {
      libevdev_enable_event_code(description_, EV_KEY, key, nullptr);
    }
    if (with_axes) {
      libevdev_enable_event_type(description_, EV_ABS);
      input_absinfo range{};
      range.minimum = -100;
      range.maximum = 100;
      range.flat = 5;
      for (const unsigned int axis : {ABS_X, ABS_Y, ABS_RX, ABS_RY}) {
        libevdev_enable_event_code(description_, EV_ABS, axis, &range);
      }
    }
    const int rc = libevdev_uinput_create_from_device(description_, LIBEVDEV_UINPUT_OPEN_MANAGED, &uinput_);
    INFO("uinput: " << std::strerror(-rc));
    REQUIRE(rc == 0);
    REQUIRE(libevdev_uinput_get_devnode(uinput_) != nullptr);
  }
  ~VirtualPad() { unplug(); libevdev_free(description_); }
  VirtualPad(const VirtualPad&) = delete;
  VirtualPad& operator=(const VirtualPad&) = delete;

  std::string path() const { return libevdev_uinput_get_devnode(uinput_); }
  /// The events, then a SYN_REPORT.
  void report(std::initializer_list<Event> events) {
    for (const Event& event : events) {
      REQUIRE(libevdev_uinput_write_event(uinput_, event.type, event.code, event.value) == 0);
    }
    REQUIRE(libevdev_uinput_write_event(uinput_, EV_SYN, SYN_REPORT, 0) == 0);
  }
  void unplug() {
    if (uinput_ != nullptr) libevdev_uinput_destroy(uinput_);
    uinput_ = nullptr;
  }

 private:
  libevdev* description_ = nullptr;
  libevdev_uinput* uinput_ = nullptr;
};

}  // namespace

TEST_CASE("A uinput pad is read as a device, with its ranges, reports and unplugging") {
  VirtualPad device;
  const leash::test::FakeClock clock;
  EvdevGamepad pad(device.path(), clock);
  REQUIRE(pad.open().empty());
  CHECK(pad.is_evdev_device());
  CHECK(pad.decoder().range(0).minimum == -100);
  CHECK(pad.decoder().range(0).maximum == 100);
  CHECK(pad.decoder().range(0).flat == 5);

  auto sample = pad.read();  // nothing touched: neutral, connected, no wait
  CHECK(sample.ok());
  CHECK(sample.value.connected);
  CHECK(sample.value.axes[JoystickState::kTurnAxis] == 0.0F);

  // evdev's x grows to the right, the robot's turn axis to the left.
  device.report({{EV_ABS, ABS_X, -50}, {EV_ABS, ABS_RY, 100}, {EV_KEY, BTN_EAST, 1}});
  sample = pad.read();
  CHECK(sample.value.axes[0] == 0.5F);
  CHECK(sample.value.axes[3] == -1.0F);
  CHECK(sample.value.buttons == 0b10U);
  device.report({{EV_ABS, ABS_X, 3}, {EV_KEY, BTN_EAST, 0}});  // within the flat: 0
  sample = pad.read();
  CHECK(sample.value.axes[0] == 0.0F);
  CHECK(sample.value.buttons == 0U);
  CHECK(pad.counters().reports == 2);
  CHECK(pad.counters().sync_drops == 0);

  // Far more reports than the kernel keeps for a reader: it drops events, and libevdev brings the state to the
  // device's own, which is the last report's.
  for (int i = 0; i < 2000; ++i) device.report({{EV_ABS, ABS_Y, i % 2 == 0 ? 40 : -40}});
  device.report({{EV_ABS, ABS_Y, -100}, {EV_KEY, BTN_SOUTH, 1}});
  sample = pad.read();
  CHECK(pad.counters().sync_drops >= 1);
  CHECK(sample.ok());
  CHECK(sample.value.axes[1] == 1.0F);
  CHECK(sample.value.buttons == 0b1U);
  CHECK(sample.value.axes[0] == 0.0F);

  device.unplug();
  sample = pad.read();
  CHECK(sample.ok());
  CHECK_FALSE(sample.value.connected);
  CHECK(sample.value.axes[1] == 0.0F);
  CHECK_FALSE(pad.is_open());
  CHECK(pad.counters().read_errors == 0);
}

TEST_CASE("A device without the turn axis is refused with the reason") {
  VirtualPad buttons_only(false);
  const leash::test::FakeClock clock;
  EvdevGamepad pad(buttons_only.path(), clock);
  CHECK(pad.open() == "joystick " + buttons_only.path() + ": has no absolute axis 0 (the turn axis)");
  CHECK_FALSE(pad.is_open());
}
