// The CAN bridge end to end on a bus in memory, in virtual time: the onboard controller on the real CAN drivers
// (CanRobot) and its camera on the frame file, against the Bullet robot behind CanBridge, is taught one lap of the
// circuit by the simulated teacher. The same chain as the vcan test (tests/vcan/sim_bridge_round.sh) without
// sockets or real time, so it is exact and quick.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "firmware/control/controller.hpp"
#include "hal/can/drivers/can_robot.hpp"
#include "sim/bridge/builtin_world.hpp"
#include "sim/bridge/can_bridge.hpp"
#include "sim/bridge/shared_frame_camera.hpp"
#include "sim/world/world_file.hpp"
#include "tests/support/fake_can_bus.hpp"
#include "tests/support/fake_devices.hpp"

namespace {

namespace bridge = leash::sim::bridge;

std::string frame_path() {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("leash-bridge-test-" + std::to_string(getpid()));
  return path.string();
}

}  // namespace

TEST_CASE("The controller on CAN drivers is taught one lap of the circuit through the bridge") {
  const leash::sim::WorldLoad world = leash::sim::parse_world(bridge::kFig4WorldYaml, "builtin:fig4", "");
  REQUIRE(world.ok());
  leash::test::FakeClock clock;
  leash::test::FakeCanBus bridge_bus;
  leash::test::FakeCanBus robot_bus;
  bridge_bus.connect(robot_bus);
  robot_bus.connect(bridge_bus);

  const std::string path = frame_path();
  bridge::SharedFrameWriter frames(path);
  bridge::CanBridgeParameters parameters;
  parameters.circuit.radius_m = 0.6F;
  bridge::CanBridge sim_bridge(bridge_bus, world.world(), parameters, 0.0, &frames);
  bridge::SharedFrameCamera camera(path, clock);
  leash::hal::can::CanRobot robot(robot_bus, clock, camera);
  auto controller = std::make_unique<leash::Controller<leash::DefaultCapacity>>();
  robot.wheels.start();

  // 1 ms bus polls, a control step every 50 ms, as leash_bridge_controller runs them.
  std::uint64_t moving_steps = 0;
  std::uint64_t stops_after_first_move = 0;
  constexpr int kMaxMs = 150000;
  int ms = 0;
  for (; ms < kMaxMs && sim_bridge.rounds().empty(); ++ms) {
    clock.time_s = ms * 1e-3;
    bridge_bus.poll(clock.time_s);
    sim_bridge.step(clock.time_s);
    robot_bus.poll(clock.time_s);
    if (ms % 50 != 0) continue;
    const leash::ControllerCommand command = controller->step(robot.io.read_snapshot());
    robot.io.apply(command);
    if (command.safety_stop != leash::SafetyStop::none && moving_steps > 0) ++stops_after_first_move;
    if (command.wheels.left_radps != 0.0F || command.wheels.right_radps != 0.0F) ++moving_steps;
  }
  std::filesystem::remove(path);
  INFO("virtual time " << ms * 1e-3 << " s, corrections " << sim_bridge.corrections());

  REQUIRE(sim_bridge.rounds().size() == 1);
  CHECK(sim_bridge.rounds()[0].corrections >= 1);
  CHECK(controller->navigator().network().place_cells.size() >= 1);
  CHECK(moving_steps > 0);
  // In virtual time every frame comes on time, so once every device has reported nothing stops the robot (in the
  // VM, a starved vCPU delays frames: docs/can/bridge.md).
  CHECK(stops_after_first_move == 0);
  CHECK(camera.counters().delivered > 0);
  CHECK(sim_bridge.counters().slipped_s == 0.0);
  CHECK(sim_bridge.counters().pan_commands > 0);
  CHECK(bridge_bus.rx.decode_errors == 0);
  CHECK(robot_bus.rx.decode_errors == 0);
  CHECK(robot_bus.rx.unknown_id == 0);
  WARN("lap in " << sim_bridge.rounds()[0].sim_time_s << " s of sim time, " << sim_bridge.rounds()[0].corrections
                 << " corrections, " << controller->navigator().network().place_cells.size() << " place cells, "
                 << moving_steps << " moving steps");
}

TEST_CASE("The bridge refuses a tick or a period that is not positive") {
  const leash::sim::WorldLoad world = leash::sim::parse_world(bridge::kFig4WorldYaml, "builtin:fig4", "");
  REQUIRE(world.ok());
  leash::test::FakeCanBus bus;
  bridge::CanBridgeParameters zero_tick;
  zero_tick.physics_tick_s = 0.0;
  CHECK_THROWS_AS(bridge::CanBridge(bus, world.world(), zero_tick, 0.0, nullptr), std::invalid_argument);
  bridge::CanBridgeParameters nan_period;
  nan_period.teacher_period_s = std::nan("");
  CHECK_THROWS_AS(bridge::CanBridge(bus, world.world(), nan_period, 0.0, nullptr), std::invalid_argument);
}
