// The emulator's devices against the real drivers over a two-way fake bus, 1 ms steps of a fake clock: the ODrive
// state machine, encoder integration and error injection; the IO node's rates, counters, silence and commands.
#include <cmath>
#include <functional>
#include <numbers>

#include <catch2/catch.hpp>

#include "hal/can/drivers/can_compass.hpp"
#include "hal/can/drivers/can_gripper.hpp"
#include "hal/can/drivers/can_joystick.hpp"
#include "hal/can/drivers/can_pan_servo.hpp"
#include "hal/can/drivers/can_ultrasonic.hpp"
#include "hal/can/drivers/can_wheel_motors.hpp"
#include "hal/can/drivers/io_node_heartbeat.hpp"
#include "hal/can/emulator/emulator.hpp"
#include "tests/support/fake_can_bus.hpp"
#include "tests/support/fake_devices.hpp"

namespace can = leash::hal::can;
namespace emulator = leash::hal::can::emulator;
using leash::SampleStatus;
using leash::WheelSide;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

/// leash and the devices on one bus, stepped together.
struct Rig {
  leash::test::FakeClock clock;
  leash::test::FakeCanBus leash_side;
  leash::test::FakeCanBus device_side;
  emulator::Emulator devices{device_side, {}, 0.0};

  Rig() {
    leash_side.connect(device_side);
    device_side.connect(leash_side);
  }

  /// Runs 1 ms steps for duration_s, calling each_step (the control loop's part) every 50 ms.
  void run(double duration_s, const std::function<void()>& each_step = [] {}) {
    const int steps = static_cast<int>(std::lround(duration_s * 1000.0));
    for (int i = 0; i < steps; ++i) {
      clock.time_s += 0.001;
      device_side.poll(clock.time_s);
      devices.step(clock.time_s);
      leash_side.poll(clock.time_s);
      if (std::lround(clock.time_s * 1000.0) % 50 == 0) each_step();
    }
  }
};

}  // namespace

TEST_CASE("Emulated axes go closed loop on request and integrate the commanded speed into the estimates") {
  Rig rig;
  can::CanWheelMotors wheels(rig.leash_side, rig.clock);
  rig.run(0.1);
  CHECK(rig.devices.axis(WheelSide::left)->state() == can::odrive::AxisState::idle);
  CHECK(wheels.read().status == SampleStatus::ok);  // idle axes report, and idle is no error

  wheels.start();
  const auto turn = [&] { wheels.command(2.0F * kPi, -2.0F * kPi); };  // one wheel turn per second each way
  turn();
  rig.run(0.2, turn);
  CHECK(rig.devices.axis(WheelSide::left)->state() == can::odrive::AxisState::closed_loop_control);
  CHECK(wheels.axis(WheelSide::left).state() == can::odrive::AxisState::closed_loop_control);
  const leash::Sample<leash::WheelState> sample = wheels.read();
  REQUIRE(sample.status == SampleStatus::ok);
  CHECK(sample.value.velocity_radps[0] == Approx(2.0F * kPi));
  CHECK(sample.value.velocity_radps[1] == Approx(-2.0F * kPi));
  // Estimates come every 10 ms: up to 0.063 rad behind.
  CHECK(sample.value.position_rad[0] == Approx(0.2 * 2.0 * kPi).margin(0.08));
  CHECK(sample.stamp_s > rig.clock.time_s - 0.011);
}

TEST_CASE("An injected axis error faults the wheels and stops the axis, and clear_errors with a command recovers") {
  Rig rig;
  can::CanWheelMotors wheels(rig.leash_side, rig.clock);
  wheels.start();
  rig.run(0.2, [&] { wheels.command(1.0F, 1.0F); });
  rig.devices.axis(WheelSide::right)->inject_error(0x800);
  rig.run(0.15, [&] { wheels.command(1.0F, 1.0F); });
  CHECK(wheels.read().status == SampleStatus::fault);
  CHECK(rig.devices.axis(WheelSide::right)->velocity_setpoint_revps() == 0.0F);

  wheels.clear_errors();
  rig.run(0.5, [&] { wheels.command(1.0F, 1.0F); });  // the retry asks for closed loop once the error is gone
  CHECK(wheels.read().status == SampleStatus::ok);
  CHECK(rig.devices.axis(WheelSide::right)->state() == can::odrive::AxisState::closed_loop_control);
}

TEST_CASE("A safety stop puts the emulated axes in idle (or Estop) and the wheels stand") {
  const bool estop = GENERATE(false, true);
  Rig rig;
  can::CanWheelMotors wheels(rig.leash_side, rig.clock, {.estop_on_stop = estop});
  wheels.start();
  rig.run(0.2, [&] { wheels.command(3.0F, 3.0F); });
  rig.run(0.1, [&] { wheels.stop(); });
  const emulator::OdriveAxisDevice& left = *rig.devices.axis(WheelSide::left);
  CHECK(left.state() == can::odrive::AxisState::idle);
  CHECK(left.axis_error() == (estop ? emulator::kAxisErrorEstopRequested : 0U));
  CHECK(wheels.read().value.velocity_radps[0] == 0.0F);
  rig.run(0.2, [&] { wheels.command(3.0F, 3.0F); });
  CHECK(left.state() == can::odrive::AxisState::closed_loop_control);
  CHECK(left.axis_error() == 0U);
}

TEST_CASE("The emulated IO node sends every frame at its documented rate with a counter that never skips") {
  Rig rig;
  can::CanCompass compass(rig.leash_side, rig.clock);
  can::CanPanServo pan(rig.leash_side, rig.clock);
  can::CanUltrasonic ultrasonic(rig.leash_side, rig.clock);
  can::CanGripper gripper(rig.leash_side, rig.clock);
  can::CanJoystick joystick(rig.leash_side, rig.clock);
  rig.run(1.0);
  const emulator::IoNodeDevice& node = *rig.devices.io_node();
  CHECK(node.sent(emulator::IoFrame::compass) == 50);
  CHECK(node.sent(emulator::IoFrame::pan_status) == 50);
  CHECK(node.sent(emulator::IoFrame::joystick) == 50);
  CHECK(node.sent(emulator::IoFrame::ultrasonic) == 20);
  CHECK(node.sent(emulator::IoFrame::gripper_status) == 10);
  CHECK(node.sent(emulator::IoFrame::heartbeat) == 10);
  CHECK(compass.device().watch().frames() == 50);
  CHECK(compass.device().watch().lost_frames() == 0);
  CHECK(compass.read().status == SampleStatus::ok);
  CHECK(ultrasonic.read().value == Approx(4.0F));
  CHECK(gripper.read().value.width_m == Approx(0.10F));
  CHECK(joystick.read().value.connected);
  // No driver here reads the node's heartbeat or the two axes' heartbeats and estimates.
  CHECK(rig.leash_side.rx.unknown_id == 10 + 2 * (10 + 100));
}

TEST_CASE("A silenced emulated device goes stale within two of its periods and is ok when it returns") {
  Rig rig;
  can::CanCompass compass(rig.leash_side, rig.clock);
  rig.run(0.1);
  REQUIRE(compass.read().status == SampleStatus::ok);
  rig.devices.io_node()->set_silent(emulator::IoFrame::compass, true);
  rig.run(0.041);
  CHECK(compass.read().status == SampleStatus::stale);
  rig.devices.io_node()->set_silent(emulator::IoFrame::compass, false);
  rig.run(0.021);
  CHECK(compass.read().status == SampleStatus::ok);
}

TEST_CASE("The emulated pan servo and gripper follow their commands") {
  Rig rig;
  can::CanPanServo pan(rig.leash_side, rig.clock);
  can::CanGripper gripper(rig.leash_side, rig.clock);
  gripper.command({leash::GripperAction::close_big, 0.06F});
  // From the first command at 0.05 s, 2 rad/s reaches 0.5 rad in 0.25 s.
  rig.run(0.4, [&] { pan.command(0.5F, 2.0F); });
  CHECK(pan.read().value.angle_rad == Approx(0.5F).margin(1e-3));
  CHECK_FALSE(pan.read().value.moving);
  rig.run(0.3);  // 0.04 m of travel at 0.1 m/s, reported every 100 ms
  CHECK(gripper.read().value.width_m == Approx(0.06F).margin(1e-3));
  CHECK(gripper.read().value.holding);
  CHECK(rig.devices.io_node()->lost_pan_commands() == 0);
}

TEST_CASE("The emulated IO node's heartbeat says booting, then operational, and degraded while a device is not ok") {
  Rig rig;
  can::IoNodeHeartbeat heartbeat(rig.leash_side);
  can::CanCompass compass(rig.leash_side, rig.clock);
  rig.run(0.001);
  CHECK(heartbeat.node_state() == can::io_node::NodeState::booting);  // the first tick sends the heartbeat first
  rig.run(0.2);
  CHECK(heartbeat.node_state() == can::io_node::NodeState::operational);
  rig.devices.io_node()->readings().compass.status = can::io_node::DeviceStatus::fault;
  rig.run(0.2);
  CHECK(heartbeat.node_state() == can::io_node::NodeState::degraded);
  CHECK(compass.read().status == SampleStatus::fault);
  CHECK(heartbeat.status(rig.clock.time_s) == SampleStatus::ok);
  CHECK(heartbeat.uptime_ms() >= 300U);
}
