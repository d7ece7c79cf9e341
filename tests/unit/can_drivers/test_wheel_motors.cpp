// CanWheelMotors on a fake bus: arming the axes, speed conversion, stop (idle or Estop), heartbeats and errors.
#include <cmath>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "hal/can/codec/odrive_messages.hpp"
#include "hal/can/drivers/can_wheel_motors.hpp"
#include "tests/support/fake_can_bus.hpp"
#include "tests/support/fake_devices.hpp"

namespace can = leash::hal::can;
namespace odrive = leash::hal::can::odrive;
using leash::SampleStatus;
using leash::WheelSide;
using leash::test::FakeCanBus;
using leash::test::FakeClock;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

template <typename Message>
can::CanFrame frame_of(std::uint8_t node, const Message& message) {
  const can::Encoded encoded = odrive::encode(node, message);
  REQUIRE(encoded.ok());
  return encoded.frame;
}

/// The message ids of the frames sent to `node`, in order.
std::vector<std::uint8_t> commands_to(const FakeCanBus& bus, std::uint8_t node) {
  std::vector<std::uint8_t> ids;
  for (const can::CanFrame& frame : bus.sent) {
    if (can::node_id_of(frame.id) == node) ids.push_back(can::message_id_of(frame.id));
  }
  return ids;
}

odrive::AxisState requested_state(const can::CanFrame& frame, std::uint8_t node) {
  const auto decoded = odrive::decode<odrive::SetAxisState>(node, frame);
  REQUIRE(decoded.ok());
  return decoded.message.requested_state;
}

void feed_axis(FakeCanBus& bus, std::uint8_t node, double now_s, odrive::EncoderEstimates estimates,
               std::uint32_t state = 0x80000008U, std::uint32_t error = 0) {
  bus.deliver(frame_of(node, odrive::Heartbeat{.axis_error = error, .axis_state = state}), now_s);
  bus.deliver(frame_of(node, estimates), now_s);
}

constexpr std::uint8_t kSetAxisState = odrive::layouts::kSetAxisState.message_id;
constexpr std::uint8_t kSetControllerMode = odrive::layouts::kSetControllerMode.message_id;
constexpr std::uint8_t kSetInputVel = odrive::layouts::kSetInputVel.message_id;
constexpr std::uint8_t kEstop = odrive::layouts::kEstop.message_id;
constexpr std::uint8_t kClearErrors = odrive::layouts::kClearErrors.message_id;

}  // namespace

TEST_CASE("CanWheelMotors start() puts both axes in closed-loop velocity control and sends zero speed") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanWheelMotors wheels(bus, clock);
  CHECK(bus.sent.empty());
  wheels.start();
  for (const std::uint8_t node : {0, 1}) {
    CHECK(commands_to(bus, node) == std::vector<std::uint8_t>{kSetControllerMode, kSetAxisState, kSetInputVel});
  }
  const auto mode = odrive::decode<odrive::SetControllerMode>(0, bus.sent[0]);
  REQUIRE(mode.ok());
  CHECK(mode.message.control_mode == odrive::ControlMode::velocity_control);
  CHECK(mode.message.input_mode == odrive::InputMode::passthrough);
  CHECK(requested_state(bus.sent[1], 0) == odrive::AxisState::closed_loop_control);
}

TEST_CASE("CanWheelMotors converts wheel rad/s to motor rev/s with the gear ratio and each side's direction") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanWheelMotors wheels(bus, clock, {.motor_turns_per_wheel_turn = 4.0F, .direction = {1.0F, -1.0F}});
  wheels.command(2.0F * kPi, kPi);
  const auto left = odrive::decode<odrive::SetInputVel>(0, bus.sent_with_id(0x00D).back());
  const auto right = odrive::decode<odrive::SetInputVel>(1, bus.sent_with_id(0x02D).back());
  CHECK(left.message.input_vel_revps == Approx(4.0F));
  CHECK(right.message.input_vel_revps == Approx(-2.0F));

  feed_axis(bus, 0, 0.0, {.pos_estimate_rev = 8.0F, .vel_estimate_revps = 4.0F});
  feed_axis(bus, 1, 0.0, {.pos_estimate_rev = -2.0F, .vel_estimate_revps = -2.0F});
  const leash::Sample<leash::WheelState> sample = wheels.read();
  REQUIRE(sample.status == SampleStatus::ok);
  CHECK(sample.value.position_rad[0] == Approx(4.0F * kPi));
  CHECK(sample.value.velocity_radps[0] == Approx(2.0F * kPi));
  CHECK(sample.value.position_rad[1] == Approx(kPi));
  CHECK(sample.value.velocity_radps[1] == Approx(kPi));
}

TEST_CASE("CanWheelMotors reads the closed-loop state under firmware 0.5.2's flag bits") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanWheelMotors wheels(bus, clock);
  feed_axis(bus, 0, 0.0, {}, 0x80000008U);
  CHECK(wheels.axis(WheelSide::left).state() == odrive::AxisState::closed_loop_control);
}

TEST_CASE("CanWheelMotors stop() sends zero speed and idle once, and command() re-arms") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanWheelMotors wheels(bus, clock);
  wheels.command(1.0F, 1.0F);
  bus.sent.clear();
  wheels.stop();
  wheels.stop();
  CHECK(commands_to(bus, 0) == std::vector<std::uint8_t>{kSetInputVel, kSetAxisState, kSetInputVel});
  CHECK(requested_state(bus.sent_with_id(0x007).front(), 0) == odrive::AxisState::idle);
  CHECK(odrive::decode<odrive::SetInputVel>(0, bus.sent_with_id(0x00D).back()).message.input_vel_revps == 0.0F);
  CHECK(wheels.stops() == 1);
  bus.sent.clear();
  wheels.command(1.0F, 1.0F);
  CHECK(commands_to(bus, 1) == std::vector<std::uint8_t>{kSetControllerMode, kSetAxisState, kSetInputVel});
}

TEST_CASE("CanWheelMotors with estop_on_stop sends Estop, and clears the error before re-arming") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanWheelMotors wheels(bus, clock, {.estop_on_stop = true});
  wheels.command(1.0F, 1.0F);
  bus.sent.clear();
  wheels.stop();
  CHECK(commands_to(bus, 0) == std::vector<std::uint8_t>{kSetInputVel, kEstop});
  bus.sent.clear();
  wheels.command(0.5F, 0.5F);
  CHECK(commands_to(bus, 0) ==
        std::vector<std::uint8_t>{kClearErrors, kSetControllerMode, kSetAxisState, kSetInputVel});
}

TEST_CASE("CanWheelMotors reads stale without heartbeat or estimates, fault on an axis error, ok again after") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanWheelMotors wheels(bus, clock);
  CHECK(wheels.read().status == SampleStatus::stale);
  feed_axis(bus, 0, 0.0, {.pos_estimate_rev = 1.0F});
  CHECK(wheels.read().status == SampleStatus::stale);  // the right axis has not spoken
  feed_axis(bus, 1, 0.0, {.pos_estimate_rev = 1.0F});
  CHECK(wheels.read().status == SampleStatus::ok);
  clock.time_s = 0.021;  // estimates every 10 ms: two periods passed
  CHECK(wheels.read().status == SampleStatus::stale);

  feed_axis(bus, 1, 0.03, {.pos_estimate_rev = 2.0F}, 1, 0x800);  // watchdog expired: idle with an error
  feed_axis(bus, 0, 0.03, {.pos_estimate_rev = 2.0F});
  clock.time_s = 0.03;
  const leash::Sample<leash::WheelState> faulted = wheels.read();
  CHECK(faulted.status == SampleStatus::fault);
  CHECK(faulted.value.position_rad[1] == Approx(2.0F * kPi));  // the last ok sample
  CHECK(wheels.axis(WheelSide::right).axis_error() == 0x800U);

  bus.sent.clear();
  wheels.clear_errors();
  CHECK(commands_to(bus, 0) == std::vector<std::uint8_t>{kClearErrors});
  CHECK(commands_to(bus, 1) == std::vector<std::uint8_t>{kClearErrors});
  feed_axis(bus, 1, 0.04, {.pos_estimate_rev = 3.0F});
  feed_axis(bus, 0, 0.04, {.pos_estimate_rev = 3.0F});
  clock.time_s = 0.04;
  CHECK(wheels.read().status == SampleStatus::ok);
}

TEST_CASE("CanWheelMotors asks again for closed loop while a heartbeat shows the axis idle without an error") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanWheelMotors wheels(bus, clock);
  wheels.command(1.0F, 1.0F);
  feed_axis(bus, 0, 0.1, {}, 1);  // left stayed idle: the request was lost
  feed_axis(bus, 1, 0.1, {}, 8);
  bus.sent.clear();
  clock.time_s = 0.1;
  wheels.command(1.0F, 1.0F);
  CHECK(commands_to(bus, 0) == std::vector<std::uint8_t>{kSetInputVel});  // within state_retry_s
  bus.sent.clear();
  clock.time_s = 0.25;
  feed_axis(bus, 0, 0.25, {}, 1);
  feed_axis(bus, 1, 0.25, {}, 8);
  wheels.command(1.0F, 1.0F);
  CHECK(commands_to(bus, 0) == std::vector<std::uint8_t>{kSetControllerMode, kSetAxisState, kSetInputVel});
  CHECK(commands_to(bus, 1) == std::vector<std::uint8_t>{kSetInputVel});
}

TEST_CASE("CanWheelMotors drops a speed that is not finite, and counts estimates that are not finite") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanWheelMotors wheels(bus, clock);
  wheels.command(std::nanf(""), 1.0F);
  CHECK(bus.sent.empty());
  CHECK(wheels.dropped_commands() == 1);

  feed_axis(bus, 0, 0.0, {.pos_estimate_rev = 1.0F});
  feed_axis(bus, 1, 0.0, {.pos_estimate_rev = 1.0F});
  can::CanFrame nan_frame = frame_of(0, odrive::EncoderEstimates{});
  nan_frame.data[3] = 0x7F;  // float bits 0x7FC00000: NaN
  nan_frame.data[2] = 0xC0;
  bus.deliver(nan_frame, 0.005);
  CHECK(bus.rx.decode_errors == 1);
  CHECK(wheels.axis(WheelSide::left).counters().out_of_range == 1);
  const leash::Sample<leash::WheelState> sample = wheels.read();
  CHECK(sample.status == SampleStatus::out_of_range);
  CHECK(sample.value.position_rad[0] == Approx(2.0F * kPi));
}

TEST_CASE("CanWheelMotors reads fault while the bus is off") {
  FakeCanBus bus;
  FakeClock clock;
  can::CanWheelMotors wheels(bus, clock);
  feed_axis(bus, 0, 0.0, {});
  feed_axis(bus, 1, 0.0, {});
  REQUIRE(wheels.read().status == SampleStatus::ok);
  bus.bus_off_now = true;
  CHECK(wheels.read().status == SampleStatus::fault);
  bus.bus_off_now = false;
  CHECK(wheels.read().status == SampleStatus::ok);
}
