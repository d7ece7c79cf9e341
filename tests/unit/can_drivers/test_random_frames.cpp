// Random frames on every id of leash's nodes, at random lengths, reach all drivers at once: none crashes, every frame
// is counted once, and no sample that reads ok carries a value outside its device's range.
#include <cmath>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include "hal/can/drivers/can_compass.hpp"
#include "hal/can/drivers/can_gripper.hpp"
#include "hal/can/drivers/can_joystick.hpp"
#include "hal/can/drivers/can_pan_servo.hpp"
#include "hal/can/drivers/can_ultrasonic.hpp"
#include "hal/can/drivers/can_wheel_motors.hpp"
#include "hal/can/drivers/io_node_heartbeat.hpp"
#include "tests/support/fake_can_bus.hpp"
#include "tests/support/fake_devices.hpp"

namespace can = leash::hal::can;

TEST_CASE("Random frames to every driver: each counted once, no out-of-range value read ok") {
  leash::test::FakeCanBus bus;
  leash::test::FakeClock clock;
  can::CanWheelMotors wheels(bus, clock);
  can::CanPanServo pan(bus, clock);
  can::CanCompass compass(bus, clock);
  can::CanUltrasonic ultrasonic(bus, clock);
  can::CanGripper gripper(bus, clock);
  can::CanJoystick joystick(bus, clock);
  can::IoNodeHeartbeat node(bus);

  std::mt19937 random(20261212);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> length(0, 8);
  std::uniform_int_distribution<int> message(0, 31);
  const std::array<std::uint8_t, 3> nodes{0, 1, 8};
  int ok_samples = 0;
  constexpr int kFrames = 50000;
  for (int i = 0; i < kFrames; ++i) {
    can::CanFrame frame;
    frame.id = can::frame_id(nodes[static_cast<std::size_t>(i % 3)], static_cast<std::uint8_t>(message(random)));
    // Mostly full frames, so that values get decoded, not only refused for their length.
    frame.dlc = static_cast<std::uint8_t>(i % 4 == 0 ? length(random) : 8);
    for (std::uint8_t& data : frame.data) data = static_cast<std::uint8_t>(byte(random));
    clock.time_s += 0.001;
    bus.deliver(frame, clock.time_s);

    if (const auto sample = compass.read(); sample.ok()) {
      ++ok_samples;
      REQUIRE(sample.value >= 0.0F);
      REQUIRE(sample.value < 2.0F * std::numbers::pi_v<float>);
    }
    if (const auto sample = ultrasonic.read(); sample.ok()) {
      REQUIRE(sample.value >= 0.02F);
      REQUIRE(sample.value <= 10.0F);
    }
    if (const auto sample = pan.read(); sample.ok()) REQUIRE(std::fabs(sample.value.angle_rad) <= 3.0F);
    if (const auto sample = gripper.read(); sample.ok()) {
      REQUIRE(sample.value.width_m >= 0.0F);
      REQUIRE(sample.value.width_m <= 0.105F);
    }
    if (const auto sample = joystick.read(); sample.ok()) {
      for (const float axis : sample.value.axes) REQUIRE(std::fabs(axis) <= 1.0F);
    }
    if (const auto sample = wheels.read(); sample.ok()) {
      for (int side = 0; side < 2; ++side) {
        REQUIRE(std::isfinite(sample.value.position_rad[static_cast<std::size_t>(side)]));
        REQUIRE(std::isfinite(sample.value.velocity_radps[static_cast<std::size_t>(side)]));
      }
    }
  }
  const can::RxCounters& rx = bus.rx;
  CHECK(rx.frames == kFrames);
  CHECK(rx.dispatched + rx.unknown_id + rx.wrong_length + rx.decode_errors == rx.frames);
  // Random bytes pass as often as not: enough ok samples that the checks above were exercised.
  CHECK(ok_samples > 100);
  CHECK(rx.dispatched > 1000);
  CHECK(rx.decode_errors > 1000);
}
