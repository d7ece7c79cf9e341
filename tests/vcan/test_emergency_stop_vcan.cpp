// The runtime's watchdog on a real SocketCAN bus (vcan0 in the VM): a control loop that stops kicking it gets its
// ODrive axes stopped on the wire by the watchdog's own thread, with no bus poll from the stalled loop. The test's
// raw socket plays the axes.

#include <linux/can.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "hal/can/codec/odrive_messages.hpp"
#include "hal/can/drivers/odrive_emergency_stop.hpp"
#include "host/runtime/loop_watchdog.hpp"
#include "tests/vcan/raw_can_socket.hpp"

namespace can = leash::hal::can;
namespace odrive = leash::hal::can::odrive;
using Clock = std::chrono::steady_clock;

namespace {

constexpr can::CanNodeIds kIds{.left_axis = 3, .right_axis = 4, .io_node = 10};

can::CanFrame codec_frame(const canfd_frame& raw) {
  can::CanFrame frame;
  frame.id = raw.can_id & CAN_SFF_MASK;
  frame.dlc = raw.len;
  std::copy_n(raw.data, std::min<std::size_t>(raw.len, can::CanFrame::kMaxDataBytes), frame.data.begin());
  return frame;
}

}  // namespace

TEST_CASE("vcan emergency stop: a stalled loop's axes get zero velocity then idle from the watchdog's thread") {
  leash::vcan_test::RawCanSocket axes("vcan0");
  can::OdriveEmergencyStop stop;
  const can::OpenResult opened = stop.open("vcan0", kIds);
  REQUIRE(opened.ok());

  leash::runtime::LoopWatchdog watchdog([&stop] { stop.send(); }, {.stall_after_s = 0.15, .check_period_s = 0.02});
  // The loop runs at 20 Hz for a while, then stalls: this thread stops kicking and only listens.
  for (int step = 0; step < 10; ++step) {
    watchdog.kick();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  watchdog.kick();
  const auto last_kick = Clock::now();
  std::vector<can::CanFrame> frames;
  double first_frame_s = -1.0;
  while (frames.size() < 4) {
    const auto received = axes.receive(2000);
    if (!received) break;
    if (first_frame_s < 0.0) first_frame_s = std::chrono::duration<double>(Clock::now() - last_kick).count();
    frames.push_back(codec_frame(received->frame));
  }
  // The watchdog counts the stop once its action has returned, just after the frames went out.
  for (int wait = 0; wait < 100 && watchdog.stops() == 0; ++wait) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::printf("emergency stop: first frame %.1f ms after the last kick (stall_after_s 150 ms), watchdog reaction %.1f ms\n",
              first_frame_s * 1e3, watchdog.last_reaction_s() * 1e3);

  REQUIRE(frames.size() == 4);
  CHECK(watchdog.stops() == 1);
  CHECK(stop.sends() == 1);
  CHECK(stop.failures() == 0);
  // Not before the stall: the loop kicked every 50 ms until then.
  CHECK(first_frame_s >= 0.15);
  const std::array<std::uint8_t, 2> nodes{kIds.left_axis, kIds.right_axis};
  for (std::size_t axis = 0; axis < nodes.size(); ++axis) {
    INFO("axis node " << static_cast<int>(nodes[axis]));
    const auto velocity = odrive::decode<odrive::SetInputVel>(nodes[axis], frames[2 * axis]);
    REQUIRE(velocity.ok());
    CHECK(velocity.message.input_vel_revps == 0.0F);
    const auto state = odrive::decode<odrive::SetAxisState>(nodes[axis], frames[2 * axis + 1]);
    REQUIRE(state.ok());
    CHECK(state.message.requested_state == odrive::AxisState::idle);
  }
  // One stop per stall: nothing more while the loop stays stalled.
  CHECK_FALSE(axes.receive(300).has_value());
}

TEST_CASE("vcan emergency stop: a missing interface is named, and an unopened stop counts its failures") {
  can::OdriveEmergencyStop stop;
  const can::OpenResult opened = stop.open("vcan9", kIds);
  CHECK_FALSE(opened.ok());
  CHECK(opened.error == can::OpenError::no_such_interface);
  CHECK(opened.message.find("vcan9") != std::string::npos);
  CHECK_FALSE(stop.send());
  CHECK(stop.failures() == 4);
}
