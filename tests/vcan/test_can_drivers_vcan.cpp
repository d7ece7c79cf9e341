// Every CAN driver against the emulated devices over vcan0, each side with its own SocketCanTransport: values as the
// devices report them, commands acted on, a device that goes silent stale and ok again, an axis error and its
// clearing, out-of-range frames injected on the wire, an injected bus-off and the restart.
#include <linux/can.h>
#include <linux/can/error.h>

#include <array>
#include <cmath>
#include <numbers>
#include <span>

#include <catch2/catch.hpp>

#include <algorithm>

#include "hal/can/codec/io_node_messages.hpp"
#include "hal/can/drivers/can_compass.hpp"
#include "hal/can/drivers/can_gripper.hpp"
#include "hal/can/drivers/can_joystick.hpp"
#include "hal/can/drivers/can_pan_servo.hpp"
#include "hal/can/drivers/can_ultrasonic.hpp"
#include "hal/can/drivers/can_wheel_motors.hpp"
#include "hal/can/drivers/io_node_heartbeat.hpp"
#include "tests/vcan/can_rig.hpp"
#include "tests/vcan/raw_can_socket.hpp"

namespace can = leash::hal::can;
namespace emulator = leash::hal::can::emulator;
namespace io = leash::hal::can::io_node;
using leash::SampleStatus;
using leash::WheelSide;
using leash::vcan_test::CanRig;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr double kTimeout_s = 3.0;  // bounds every wait; TCG is slow, the frames themselves come within 100 ms

/// All six drivers and the node's heartbeat on leash's side of the rig.
struct Drivers {
  can::CanWheelMotors wheels;
  can::CanPanServo pan;
  can::CanCompass compass;
  can::CanUltrasonic ultrasonic;
  can::CanGripper gripper;
  can::CanJoystick joystick;
  can::IoNodeHeartbeat node;

  explicit Drivers(CanRig& rig)
      : wheels(rig.leash_bus, rig.clock),
        pan(rig.leash_bus, rig.clock),
        compass(rig.leash_bus, rig.clock),
        ultrasonic(rig.leash_bus, rig.clock),
        gripper(rig.leash_bus, rig.clock),
        joystick(rig.leash_bus, rig.clock),
        node(rig.leash_bus) {}

  bool all_ok() {
    return wheels.read().ok() && pan.read().ok() && compass.read().ok() && ultrasonic.read().ok() &&
           gripper.read().ok() && joystick.read().ok();
  }
};

}  // namespace

TEST_CASE("vcan drivers: every device reads ok with the values the emulated devices report") {
  CanRig rig;
  Drivers drivers(rig);
  emulator::IoNodeReadings& readings = rig.devices.io_node()->readings();
  readings.compass.heading_rad = 4.5F;
  readings.ultrasonic.range_m = 0.75F;
  readings.joystick.axes = {-0.5F, 0.0F, 0.0F, 1.0F};
  readings.joystick.buttons = 0x0004;
  rig.open();

  REQUIRE(rig.run_until([&] { return drivers.all_ok(); }, kTimeout_s) >= 0.0);
  CHECK(drivers.compass.read().value == Approx(4.5F).margin(1e-4));
  CHECK(drivers.ultrasonic.read().value == Approx(0.75F));
  CHECK(drivers.joystick.read().value.axes[0] == Approx(-0.5F));
  CHECK(drivers.joystick.read().value.pressed(2));
  CHECK(drivers.gripper.read().value.width_m == Approx(0.10F));
  CHECK(rig.leash_bus.counters().rx.decode_errors == 0);
  CHECK(rig.leash_bus.counters().rx.wrong_length == 0);
  CHECK(rig.leash_bus.counters().rx.unknown_id == 0);  // every frame the devices send has its driver
  REQUIRE(rig.run_until([&] { return drivers.node.node_state() == io::NodeState::operational; }, kTimeout_s) >= 0.0);
  CHECK(drivers.node.status(rig.clock.now_s()) == SampleStatus::ok);
  CHECK(drivers.node.restarts() == 0);
}

TEST_CASE("vcan drivers: the wheels go closed loop and turn as commanded, and a stop idles the axes") {
  CanRig rig;
  Drivers drivers(rig);
  rig.open();
  drivers.wheels.start();
  const auto drive = [&] { drivers.wheels.command(kPi, -kPi); };  // half a wheel turn per second each way
  const double armed_s = rig.run_until(
      [&] {
        return drivers.wheels.axis(WheelSide::left).state() == can::odrive::AxisState::closed_loop_control &&
               drivers.wheels.axis(WheelSide::right).state() == can::odrive::AxisState::closed_loop_control;
      },
      kTimeout_s, drive);
  REQUIRE(armed_s >= 0.0);
  // Once the speed is reached, half a second of driving turns the left wheel by kPi * 0.5 s.
  REQUIRE(rig.run_until([&] { return drivers.wheels.read().ok() &&
                                     drivers.wheels.read().value.velocity_radps[0] == Approx(kPi); },
                        kTimeout_s, drive) >= 0.0);
  const leash::Sample<leash::WheelState> started = drivers.wheels.read();
  rig.run(0.5, drive);
  // A read right after the run could land in one of the emulated CPU's hiccups (estimates are stale after 20 ms).
  REQUIRE(rig.run_until([&] { return drivers.wheels.read().ok(); }, kTimeout_s, drive) >= 0.0);
  const leash::Sample<leash::WheelState> moving = drivers.wheels.read();
  CHECK(moving.value.velocity_radps[0] == Approx(kPi));
  CHECK(moving.value.velocity_radps[1] == Approx(-kPi));
  const double driven_s = moving.stamp_s - started.stamp_s;
  CHECK(moving.value.position_rad[0] - started.value.position_rad[0] == Approx(kPi * driven_s).margin(0.1));
  CHECK(moving.value.position_rad[1] - started.value.position_rad[1] == Approx(-kPi * driven_s).margin(0.1));

  REQUIRE(rig.run_until([&] { return drivers.wheels.axis(WheelSide::left).state() == can::odrive::AxisState::idle; },
                        kTimeout_s, [&] { drivers.wheels.stop(); }) >= 0.0);
  CHECK(rig.devices.axis(WheelSide::right)->velocity_setpoint_revps() == 0.0F);
  CHECK(drivers.wheels.stops() == 1);
}

TEST_CASE("vcan drivers: an axis error faults the wheels, and clear_errors and commands bring them back") {
  CanRig rig;
  Drivers drivers(rig);
  rig.open();
  drivers.wheels.start();
  const auto drive = [&] { drivers.wheels.command(1.0F, 1.0F); };
  REQUIRE(rig.run_until([&] { return drivers.wheels.read().ok(); }, kTimeout_s, drive) >= 0.0);
  rig.devices.axis(WheelSide::left)->inject_error(0x800);
  REQUIRE(rig.run_until([&] { return drivers.wheels.read().status == SampleStatus::fault; }, kTimeout_s, drive) >=
          0.0);
  CHECK(drivers.wheels.axis(WheelSide::left).axis_error() == 0x800U);
  drivers.wheels.clear_errors();
  REQUIRE(rig.run_until(
              [&] {
                return drivers.wheels.read().ok() &&
                       rig.devices.axis(WheelSide::left)->state() == can::odrive::AxisState::closed_loop_control;
              },
              kTimeout_s, drive) >= 0.0);
}

TEST_CASE("vcan drivers: the pan servo and the gripper follow commands through the emulated node") {
  CanRig rig;
  Drivers drivers(rig);
  rig.open();
  drivers.gripper.command({leash::GripperAction::close_small, 0.03F});
  const auto sweep = [&] { drivers.pan.command(-1.0F, 6.0F); };
  REQUIRE(rig.run_until(
              [&] {
                const leash::Sample<leash::PanServoState> pan = drivers.pan.read();
                return pan.ok() && std::fabs(pan.value.angle_rad + 1.0F) < 1e-3F && !pan.value.moving;
              },
              kTimeout_s, sweep) >= 0.0);
  REQUIRE(rig.run_until([&] { return drivers.gripper.read().value.holding; }, kTimeout_s, sweep) >= 0.0);
  CHECK(drivers.gripper.read().value.width_m == Approx(0.03F).margin(1e-3));
}

TEST_CASE("vcan drivers: a device that goes silent reads stale within two periods and ok when it returns") {
  CanRig rig;
  Drivers drivers(rig);
  rig.open();
  REQUIRE(rig.run_until([&] { return drivers.ultrasonic.read().ok() && drivers.compass.read().ok(); }, kTimeout_s) >=
          0.0);
  emulator::IoNodeDevice& node = *rig.devices.io_node();
  node.set_silent(emulator::IoFrame::ultrasonic, true);
  double age_at_stale_s = 0.0;
  double oldest_ok_age_s = 0.0;  // the oldest last frame the driver still called ok
  const double stale_after_s = rig.run_until(
      [&] {
        const leash::Sample<float> sample = drivers.ultrasonic.read();
        const double age_s = rig.clock.now_s() - sample.stamp_s;
        if (sample.ok()) oldest_ok_age_s = std::max(oldest_ok_age_s, age_s);
        age_at_stale_s = age_s;
        return !sample.ok();
      },
      kTimeout_s);
  REQUIRE(stale_after_s >= 0.0);
  CHECK(drivers.ultrasonic.read().status == SampleStatus::stale);
  // Stale once the last frame is two periods (2 x 50 ms) old, and not before: the driver never calls a sample ok
  // past that age, and never stale short of it. How late after that this loop looks is the emulated CPU's doing
  // (it has seen 159 ms under load), not the driver's, so it is printed, not asserted.
  CHECK(oldest_ok_age_s <= 0.1 + 1e-3);
  CHECK(age_at_stale_s > 0.1);
  CHECK(drivers.compass.read().ok());
  node.set_silent(emulator::IoFrame::ultrasonic, false);
  REQUIRE(rig.run_until([&] { return drivers.ultrasonic.read().ok(); }, kTimeout_s) >= 0.0);

  rig.devices.axis(WheelSide::right)->set_silent(true);
  REQUIRE(rig.run_until([&] { return drivers.wheels.read().status == SampleStatus::stale; }, kTimeout_s) >= 0.0);
  rig.devices.axis(WheelSide::right)->set_silent(false);
  REQUIRE(rig.run_until([&] { return drivers.wheels.read().ok(); }, kTimeout_s) >= 0.0);
  WARN("the ultrasonic sensor read stale " << stale_after_s * 1e3 << " ms after it went silent, its last frame "
       << age_at_stale_s * 1e3 << " ms old");
}

TEST_CASE("vcan drivers: out-of-range frames injected among the device's own are counted and never read ok") {
  CanRig rig;
  Drivers drivers(rig);
  rig.open();
  REQUIRE(rig.run_until([&] { return drivers.joystick.read().ok(); }, kTimeout_s) >= 0.0);
  leash::vcan_test::RawCanSocket injector("vcan0");
  const can::Encoded encoded = io::encode(8, io::Joystick{.connected = true, .status = io::DeviceStatus::ok});
  REQUIRE(encoded.ok());
  can::CanFrame beyond = encoded.frame;
  beyond.data[0] = static_cast<std::uint8_t>(-101);  // axis_0 = -1.01
  injector.send(leash::vcan_test::classic_frame(beyond.id, std::span<const unsigned char>(beyond.data.data(), 8)));
  // Only leash's side polls now: the emulator sends nothing behind the bad frame, so it is the last one read.
  const double start_s = rig.clock.now_s();
  while (rig.leash_bus.counters().rx.decode_errors == 0 && rig.clock.now_s() - start_s < kTimeout_s) {
    rig.leash_bus.poll(rig.clock.now_s());
    leash::vcan_test::sleep_s(0.0005);
  }
  REQUIRE(rig.leash_bus.counters().rx.decode_errors == 1);
  CHECK(drivers.joystick.device().counters().out_of_range == 1);
  CHECK(drivers.joystick.read().status == SampleStatus::out_of_range);
  // The next frame of the device's own is good again.
  REQUIRE(rig.run_until([&] { return drivers.joystick.read().ok(); }, kTimeout_s) >= 0.0);
}

TEST_CASE("vcan drivers: an injected bus-off faults every device until the controller reports its restart") {
  CanRig rig;
  Drivers drivers(rig);
  rig.open();
  REQUIRE(rig.run_until([&] { return drivers.all_ok(); }, kTimeout_s) >= 0.0);
  leash::vcan_test::RawCanSocket injector("vcan0");
  const std::array<unsigned char, CAN_ERR_DLC> no_data{};
  injector.send(leash::vcan_test::classic_frame(CAN_ERR_FLAG | CAN_ERR_BUSOFF, no_data));
  REQUIRE(rig.run_until([&] { return rig.leash_bus.bus_off(); }, kTimeout_s) >= 0.0);
  CHECK(drivers.compass.read().status == SampleStatus::fault);
  CHECK(drivers.wheels.read().status == SampleStatus::fault);
  CHECK(drivers.joystick.read().status == SampleStatus::fault);
  injector.send(leash::vcan_test::classic_frame(CAN_ERR_FLAG | CAN_ERR_RESTARTED, no_data));
  REQUIRE(rig.run_until([&] { return drivers.all_ok(); }, kTimeout_s) >= 0.0);
  CHECK(rig.leash_bus.counters().bus.bus_off == 1);
  CHECK(rig.leash_bus.counters().bus.restarts == 1);
}

