// The IO-node drivers on a fake bus: values and statuses as the node reports them, the drivers' own range limits,
// staleness after two periods and recovery, counter skips, commands on the wire.
#include <cmath>

#include <catch2/catch.hpp>

#include "hal/can/codec/io_node_messages.hpp"
#include "hal/can/drivers/can_compass.hpp"
#include "hal/can/drivers/can_gripper.hpp"
#include "hal/can/drivers/can_joystick.hpp"
#include "hal/can/drivers/can_pan_servo.hpp"
#include "hal/can/drivers/can_ultrasonic.hpp"
#include "hal/can/drivers/io_node_heartbeat.hpp"
#include "tests/support/fake_can_bus.hpp"
#include "tests/support/fake_devices.hpp"

namespace can = leash::hal::can;
namespace io = leash::hal::can::io_node;
using leash::SampleStatus;
using leash::test::FakeCanBus;
using leash::test::FakeClock;

namespace {

constexpr std::uint8_t kNode = 8;

template <typename Message>
can::CanFrame frame_of(const Message& message) {
  const can::Encoded encoded = io::encode(kNode, message);
  REQUIRE(encoded.ok());
  return encoded.frame;
}

io::Compass compass(float heading_rad, std::uint8_t counter, io::DeviceStatus status = io::DeviceStatus::ok) {
  return {.heading_rad = heading_rad, .status = status, .counter = counter};
}

}  // namespace

TEST_CASE("CanCompass reads stale before the first frame, then the heading with the frame's arrival as stamp") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanCompass driver(bus, clock);
  CHECK(driver.read().status == SampleStatus::stale);

  clock.time_s = 1.0;
  bus.deliver(frame_of(compass(1.25F, 0)), 1.0);
  const leash::Sample<float> sample = driver.read();
  CHECK(sample.status == SampleStatus::ok);
  CHECK(sample.value == Approx(1.25F).margin(1e-4));
  CHECK(sample.stamp_s == 1.0);
  CHECK(bus.rx.dispatched == 1);
}

TEST_CASE("CanCompass goes stale two periods after the last frame and recovers when frames return") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanCompass driver(bus, clock);
  bus.deliver(frame_of(compass(1.0F, 0)), 1.0);
  clock.time_s = 1.039;
  CHECK(driver.read().status == SampleStatus::ok);
  clock.time_s = 1.041;
  const leash::Sample<float> stale = driver.read();
  CHECK(stale.status == SampleStatus::stale);
  CHECK(stale.value == Approx(1.0F).margin(1e-4));
  CHECK(stale.stamp_s == 1.0);

  bus.deliver(frame_of(compass(2.0F, 5)), 1.5);
  clock.time_s = 1.5;
  CHECK(driver.read().status == SampleStatus::ok);
  CHECK(driver.read().value == Approx(2.0F).margin(1e-4));
  CHECK(driver.device().watch().lost_frames() == 4);  // counters 1 to 4 never came
}

TEST_CASE("CanCompass maps the node's status, keeping the last good heading when it is not ok") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanCompass driver(bus, clock);
  bus.deliver(frame_of(compass(1.0F, 0)), 0.0);
  bus.deliver(frame_of(compass(3.0F, 1, io::DeviceStatus::fault)), 0.02);
  clock.time_s = 0.02;
  CHECK(driver.read().status == SampleStatus::fault);
  CHECK(driver.read().value == Approx(1.0F).margin(1e-4));
  CHECK(driver.read().stamp_s == 0.0);
  bus.deliver(frame_of(compass(3.0F, 2, io::DeviceStatus::no_data)), 0.04);
  clock.time_s = 0.04;
  CHECK(driver.read().status == SampleStatus::stale);
  bus.deliver(frame_of(compass(3.0F, 3, io::DeviceStatus::out_of_range)), 0.06);
  clock.time_s = 0.06;
  CHECK(driver.read().status == SampleStatus::out_of_range);
  CHECK(driver.device().counters().faults == 1);
}

TEST_CASE("CanCompass: a raw heading beyond 2 pi and a wrong length are counted and never read ok") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanCompass driver(bus, clock);
  bus.deliver(frame_of(compass(1.0F, 0)), 0.0);
  can::CanFrame beyond = frame_of(compass(0.0F, 1));
  beyond.data[0] = 0x70;  // raw 62832 = 0xF570: 2 pi, one step past the range
  beyond.data[1] = 0xF5;
  bus.deliver(beyond, 0.02);
  clock.time_s = 0.02;
  CHECK(driver.read().status == SampleStatus::out_of_range);
  CHECK(driver.read().value == Approx(1.0F).margin(1e-4));
  CHECK(bus.rx.decode_errors == 1);
  CHECK(driver.device().watch().lost_frames() == 0);  // the bad frame's counter (byte 7) still counts

  can::CanFrame short_frame = frame_of(compass(2.0F, 2));
  short_frame.dlc = 7;
  bus.deliver(short_frame, 0.04);
  CHECK(bus.rx.wrong_length == 1);
  CHECK(driver.device().counters().malformed == 1);
  CHECK(driver.read().status == SampleStatus::out_of_range);
}

TEST_CASE("CanUltrasonic: nothing in range reads ok at the maximum, closer than the minimum is out_of_range") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanUltrasonic driver(bus, clock);
  bus.deliver(frame_of(io::Ultrasonic{.range_m = 4.0F, .status = io::DeviceStatus::ok, .counter = 0}), 0.0);
  CHECK(driver.read().status == SampleStatus::ok);
  CHECK(driver.read().value == Approx(4.0F));
  bus.deliver(frame_of(io::Ultrasonic{.range_m = 0.01F, .status = io::DeviceStatus::ok, .counter = 1}), 0.05);
  clock.time_s = 0.05;
  CHECK(driver.read().status == SampleStatus::out_of_range);
  CHECK(driver.read().value == Approx(4.0F));
  clock.time_s = 0.05 + 0.101;  // two 50 ms periods
  CHECK(driver.read().status == SampleStatus::stale);
}

TEST_CASE("CanPanServo reads angle and motion, refuses angles beyond its travel, sends counted commands") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanPanServo driver(bus, clock);
  bus.deliver(frame_of(io::PanStatus{.angle_rad = -0.5F, .moving = true, .status = io::DeviceStatus::ok}), 0.0);
  CHECK(driver.read().status == SampleStatus::ok);
  CHECK(driver.read().value.angle_rad == Approx(-0.5F).margin(1e-4));
  CHECK(driver.read().value.moving);
  bus.deliver(frame_of(io::PanStatus{.angle_rad = 3.1F, .status = io::DeviceStatus::ok, .counter = 1}), 0.02);
  CHECK(driver.read().status == SampleStatus::out_of_range);

  clock.time_s = 2.0;
  driver.command(0.75F, 6.0F);
  driver.command(0.80F, 6.0F);
  driver.command(std::nanf(""), 6.0F);
  driver.command(0.5F, 0.0F);  // a speed must be positive
  REQUIRE(bus.sent.size() == 2);
  const auto second = io::decode<io::PanCommand>(kNode, bus.sent[1]);
  REQUIRE(second.ok());
  CHECK(second.message.target_angle_rad == Approx(0.80F).margin(1e-4));
  CHECK(second.message.speed_limit_radps == Approx(6.0F));
  CHECK(second.message.counter == 1);
  CHECK(bus.deadlines_s[1] == Approx(2.02));
  CHECK(driver.dropped_commands() == 2);
  bus.refuse_sends = true;
  driver.command(0.1F, 1.0F);
  CHECK(driver.dropped_commands() == 3);
}

TEST_CASE("CanGripper maps actions to motions, skips hold_current, and reads holding from the width state") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanGripper driver(bus, clock);
  driver.command({leash::GripperAction::hold_current, 0.0F});
  CHECK(bus.sent.empty());
  driver.command({leash::GripperAction::close_small, 0.03F});
  driver.command({leash::GripperAction::open, 0.10F});
  REQUIRE(bus.sent.size() == 2);
  const auto close = io::decode<io::GripperCommand>(kNode, bus.sent[0]);
  REQUIRE(close.ok());
  CHECK(close.message.motion == io::GripperMotion::close);
  CHECK(close.message.target_width_m == Approx(0.03F));
  CHECK(io::decode<io::GripperCommand>(kNode, bus.sent[1]).message.motion == io::GripperMotion::open);

  bus.deliver(frame_of(io::GripperStatus{.width_m = 0.03F, .width_state = io::GripperWidthState::small,
                                         .status = io::DeviceStatus::ok}),
              0.0);
  CHECK(driver.read().status == SampleStatus::ok);
  CHECK(driver.read().value.width_m == Approx(0.03F));
  CHECK(driver.read().value.holding);
  bus.deliver(frame_of(io::GripperStatus{.width_m = 0.2F, .status = io::DeviceStatus::ok, .counter = 1}), 0.1);
  CHECK(driver.read().status == SampleStatus::out_of_range);  // wider than the jaws open
  CHECK(driver.read().value.width_m == Approx(0.03F));
}

TEST_CASE("CanJoystick reads axes, buttons and connected, and an axis beyond 1 is out_of_range") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanJoystick driver(bus, clock);
  bus.deliver(frame_of(io::Joystick{.axes = {0.5F, -1.0F, 0.0F, 0.25F}, .buttons = 0x0005, .connected = true,
                                    .status = io::DeviceStatus::ok}),
              0.0);
  const leash::Sample<leash::JoystickState> sample = driver.read();
  CHECK(sample.status == SampleStatus::ok);
  CHECK(sample.value.axes[0] == Approx(0.5F));
  CHECK(sample.value.axes[1] == Approx(-1.0F));
  CHECK(sample.value.axes[3] == Approx(0.25F));
  CHECK(sample.value.buttons == 0x0005U);
  CHECK(sample.value.connected);

  can::CanFrame beyond = frame_of(io::Joystick{.status = io::DeviceStatus::ok, .counter = 1});
  beyond.data[0] = 101;  // axis_0 raw 101: 1.01
  bus.deliver(beyond, 0.02);
  CHECK(driver.read().status == SampleStatus::out_of_range);
  CHECK(driver.read().value.axes[0] == Approx(0.5F));
}

TEST_CASE("IO-node drivers of another node id ignore the default node's frames") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanCompass driver(bus, clock, can::IoNodeLink{.node_id = 9});
  bus.deliver(frame_of(compass(1.0F, 0)), 0.0);
  CHECK(bus.rx.unknown_id == 1);
  CHECK(driver.read().status == SampleStatus::stale);
}

TEST_CASE("Two drivers of one device on one bus: the second one's construction says which frame is taken") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanCompass first(bus, clock);
  CHECK_THROWS_WITH(can::CanCompass(bus, clock), Catch::Contains("0x105"));
}

TEST_CASE("IoNodeHeartbeat: node state, restarts when the uptime goes down, a foreign protocol version, silence") {
  FakeCanBus bus;
  can::IoNodeHeartbeat heartbeat(bus);
  CHECK(heartbeat.status(0.0) == SampleStatus::stale);
  bus.deliver(frame_of(io::Heartbeat{.uptime_ms = 5000, .node_state = io::NodeState::operational}), 0.0);
  CHECK(heartbeat.status(0.0) == SampleStatus::ok);
  CHECK(heartbeat.uptime_ms() == 5000U);
  bus.deliver(frame_of(io::Heartbeat{.uptime_ms = 40, .node_state = io::NodeState::booting, .counter = 0}), 0.1);
  CHECK(heartbeat.restarts() == 1);
  CHECK(heartbeat.status(0.1) == SampleStatus::ok);
  bus.deliver(frame_of(io::Heartbeat{.uptime_ms = 140, .node_state = io::NodeState::fault, .counter = 1}), 0.2);
  CHECK(heartbeat.status(0.2) == SampleStatus::fault);
  bus.deliver(frame_of(io::Heartbeat{.uptime_ms = 240, .node_state = io::NodeState::operational,
                                     .protocol_version = 2, .counter = 2}),
              0.3);
  CHECK(heartbeat.status(0.3) == SampleStatus::fault);
  CHECK(heartbeat.status(0.3 + 0.201) == SampleStatus::stale);
  CHECK(heartbeat.restarts() == 1);
}

TEST_CASE("IO-node drivers read fault while the bus is off, keeping the last value, and ok after the restart") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanCompass driver(bus, clock);
  bus.deliver(frame_of(compass(1.0F, 0)), 0.0);
  bus.bus_off_now = true;
  CHECK(driver.read().status == SampleStatus::fault);
  CHECK(driver.read().value == Approx(1.0F).margin(1e-4));
  bus.bus_off_now = false;
  CHECK(driver.read().status == SampleStatus::ok);
}
