// The robot's judgement of remote-teaching commands (host/telemetry/remote_command.hpp), without DDS.

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>

#include "host/telemetry/message_mapping.hpp"
#include "host/telemetry/remote_command.hpp"

using namespace leash;
using namespace leash::telemetry;

namespace {

RemoteCommand command(float turn_axis, double stamp_wall_s) {
  std::array<float, 4> axes{turn_axis, 0.0F, 0.0F, 0.0F};
  std::array<std::int32_t, 2> buttons{0, 1};
  sensor_msgs_msg_dds__Joy_ joy{};
  joy.header.stamp = to_time(stamp_wall_s);
  joy.axes = {4, 4, axes.data(), false};
  joy.buttons = {2, 2, buttons.data(), false};
  return command_from_joy(joy);
}

constexpr double kWall_s = 1'800'000'000.0;  // wall-clock seconds, 2027
constexpr double kControl_s = 50.0;         // the control loop's monotonic clock

}  // namespace

TEST_CASE("A Joy message becomes a command with its axes, button bits and wall-clock stamp") {
  const RemoteCommand parsed = command(0.25F, kWall_s + 0.5);
  CHECK(parsed.in_range);
  CHECK(parsed.has_axes);
  CHECK(parsed.state.axes[0] == 0.25F);
  CHECK(parsed.state.buttons == 0b10U);
  CHECK(parsed.state.connected);
  CHECK(parsed.stamp_wall_s == Approx(kWall_s + 0.5).epsilon(1e-12));
  CHECK_FALSE(command(1.5F, kWall_s).in_range);
  CHECK_FALSE(command(-1.01F, kWall_s).in_range);
  CHECK_FALSE(command(std::numeric_limits<float>::quiet_NaN(), kWall_s).in_range);
  CHECK_FALSE(command(std::numeric_limits<float>::infinity(), kWall_s).in_range);
  CHECK(command(-1.0F, kWall_s).in_range);

  sensor_msgs_msg_dds__Joy_ empty{};
  CHECK_FALSE(command_from_joy(empty).has_axes);

  // An axis beyond the four the robot uses is checked too.
  std::array<float, 6> six{0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 2.0F};
  sensor_msgs_msg_dds__Joy_ wide{};
  wide.axes = {6, 6, six.data(), false};
  CHECK_FALSE(command_from_joy(wide).in_range);
}

TEST_CASE("Before any command the joystick reads stale and neutral") {
  const RemoteCommandGate gate;
  const Sample<JoystickState> sample = gate.sample(kWall_s);
  CHECK(sample.status == SampleStatus::stale);
  CHECK(sample.value.axes[0] == 0.0F);
  CHECK_FALSE(sample.value.connected);
}

TEST_CASE("A fresh command is accepted and stamped on the control clock by its age") {
  RemoteCommandGate gate;
  CHECK(gate.take(command(0.5F, kWall_s - 0.15), kWall_s, kControl_s) == CommandVerdict::accepted);
  const Sample<JoystickState> sample = gate.sample(kWall_s);
  CHECK(sample.ok());
  CHECK(sample.value.axes[0] == 0.5F);
  CHECK(sample.stamp_s == Approx(kControl_s - 0.15));
  // 49 ms later it is 199 ms old: still ok; at 201 ms it is stale, keeping its value and stamp.
  CHECK(gate.sample(kWall_s + 0.049).ok());
  const Sample<JoystickState> later = gate.sample(kWall_s + 0.051);
  CHECK(later.status == SampleStatus::stale);
  CHECK(later.value.axes[0] == 0.5F);
  CHECK(later.stamp_s == sample.stamp_s);
}

TEST_CASE("A command stamped 300 ms ago, or too far ahead, is ignored and the joystick reads stale") {
  RemoteCommandGate gate;
  gate.take(command(0.5F, kWall_s), kWall_s, kControl_s);
  CHECK(gate.take(command(0.9F, kWall_s - 0.3 + 0.01), kWall_s + 0.01, kControl_s + 0.01) == CommandVerdict::stale);
  Sample<JoystickState> sample = gate.sample(kWall_s + 0.01);
  CHECK(sample.status == SampleStatus::stale);  // the newest command is old: the robot stops turning now
  CHECK(sample.value.axes[0] == 0.5F);

  CHECK(gate.take(command(0.9F, kWall_s + 0.1), kWall_s, kControl_s) == CommandVerdict::stale);
  CHECK(gate.sample(kWall_s).status == SampleStatus::stale);
  CHECK(gate.take(command(0.9F, kWall_s + 0.04), kWall_s, kControl_s) == CommandVerdict::accepted);
}

TEST_CASE("An out-of-range command is refused, reads out_of_range, and keeps the last good value") {
  RemoteCommandGate gate;
  gate.take(command(-0.5F, kWall_s), kWall_s, kControl_s);
  CHECK(gate.take(command(1.5F, kWall_s + 0.05), kWall_s + 0.05, kControl_s + 0.05) == CommandVerdict::refused);
  const Sample<JoystickState> sample = gate.sample(kWall_s + 0.05);
  CHECK(sample.status == SampleStatus::out_of_range);
  CHECK(sample.value.axes[0] == -0.5F);
  CHECK(sample.stamp_s == Approx(kControl_s));
  // Once the refused command is itself old, silence rules: stale.
  CHECK(gate.sample(kWall_s + 0.3).status == SampleStatus::stale);
  // The next good command is ok again.
  CHECK(gate.take(command(0.25F, kWall_s + 0.3), kWall_s + 0.3, kControl_s + 0.3) == CommandVerdict::accepted);
  CHECK(gate.sample(kWall_s + 0.3).ok());
}
