// The CAN bridge end to end on a bus in memory, in virtual time: the onboard controller on the real CAN drivers
// (CanRobot) and its camera on the frame file, against the Bullet robot behind CanBridge, is taught by the simulated
// teacher: a lap of the circuit, and a pick-and-place round with the gripper driven across the bus. The same chain
// as the vcan test (tests/vcan/runtime_round.sh) without sockets or real time, so it is exact and quick.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "firmware/control/controller.hpp"
#include "hal/can/drivers/can_robot.hpp"
#include "sim/bridge/builtin_world.hpp"
#include "sim/bridge/can_bridge.hpp"
#include "hal/linux/shared_frame_camera.hpp"
#include "sim/runner/round_statistics.hpp"
#include "sim/runner/run_report.hpp"
#include "sim/runner/sil_scenario.hpp"
#include "sim/world/world_file.hpp"
#include "tests/support/fake_can_bus.hpp"
#include "tests/support/fake_devices.hpp"

namespace {

namespace bridge = leash::sim::bridge;

leash::sim::WorldLoad fig4() { return leash::sim::parse_world(bridge::kFig4WorldYaml, "builtin:fig4", ""); }

/// What one run until the first round (or max_s) saw on both sides.
struct BridgeRun {
  std::vector<bridge::BridgeRound> rounds;
  std::uint32_t corrections = 0;
  bridge::BridgeCounters bridge_counters;
  std::size_t place_cells = 0;
  std::uint64_t moving_steps = 0;
  std::uint64_t stops_after_first_move = 0;
  std::uint64_t camera_frames = 0;
  std::uint64_t decode_errors = 0;  ///< both sides
  std::uint64_t unknown_ids = 0;    ///< the controller's side
  float held_width_m = 0.0F;        ///< the width the controller's gripper driver first read the jaws holding at
  bool holding_at_end = false;
};

/// The 0.6 m circuit's memory is taught on this seed. The bridge's laps run on its default seed, 1, whose own
/// teaching is not complete within 40 laps (seeds 1-8, three clean laps: 1 and 3 are not; the others in 5-19).
constexpr std::uint64_t kTeachingSeed = 8;

/// The bridge's 0.6 m circuit in lockstep SIL, on `seed` (1, the bridge's default), from `memory` when given.
std::unique_ptr<leash::sim::SilScenario> sil_circuit(const leash::Network<leash::DefaultCapacity>* memory = nullptr,
                                                     std::uint64_t seed = 1) {
  const leash::sim::WorldLoad world = fig4();
  REQUIRE(world.ok());
  leash::sim::SimulationParameters simulation;
  simulation.devices.seed = seed;
  leash::sim::SilScenarioParameters parameters;
  parameters.kind = leash::sim::ScenarioKind::circuit;
  parameters.circuit.radius_m = 0.6F;
  auto scenario = std::make_unique<leash::sim::SilScenario>(world.world(), simulation, parameters);
  if (memory != nullptr) scenario->load_memory(*memory);
  return scenario;
}

/// Taught in SIL until three laps in a row need no correction: what `leash_sil --scenario circuit --radius-m 0.6
/// --seed 8 --clean-rounds 3` saves (tests/vcan/teach_in_sil.sh asks for five).
std::unique_ptr<leash::Network<leash::DefaultCapacity>> taught_in_sil() {
  auto scenario = sil_circuit(nullptr, kTeachingSeed);
  std::vector<leash::sim::RoundReport> rounds;
  while (rounds.size() < 40 && !leash::sim::teaching_complete(*scenario, rounds, 3)) {
    rounds.push_back(scenario->run_round());
  }
  REQUIRE(leash::sim::teaching_complete(*scenario, rounds, 3));
  return std::make_unique<leash::Network<leash::DefaultCapacity>>(scenario->simulation().controller().navigator().network());
}

/// 1 ms bus polls, a control step every 50 ms: the controller at its default 20 Hz, from `memory` when given.
BridgeRun run_until_first_round(const bridge::CanBridgeParameters& parameters, double max_s,
                                const leash::Network<leash::DefaultCapacity>* memory = nullptr) {
  const leash::sim::WorldLoad world = fig4();
  REQUIRE(world.ok());
  leash::test::FakeClock clock;
  leash::test::FakeCanBus bridge_bus;
  leash::test::FakeCanBus robot_bus;
  bridge_bus.connect(robot_bus);
  robot_bus.connect(bridge_bus);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("leash-bridge-test-" + std::to_string(getpid()))).string();
  leash::hal::SharedFrameWriter frames(path);
  bridge::CanBridge sim_bridge(bridge_bus, world.world(), parameters, 0.0, &frames);
  leash::hal::SharedFrameCamera camera(path, clock);
  leash::hal::can::CanRobot robot(robot_bus, clock, camera);
  auto controller = std::make_unique<leash::Controller<leash::DefaultCapacity>>();
  if (memory != nullptr) controller->mutable_navigator().load_network(*memory);
  robot.wheels.start();

  BridgeRun run;
  const auto max_ms = static_cast<long>(max_s * 1e3);
  for (long ms = 0; ms < max_ms && sim_bridge.rounds().empty(); ++ms) {
    clock.time_s = static_cast<double>(ms) * 1e-3;
    bridge_bus.poll(clock.time_s);
    sim_bridge.step(clock.time_s);
    robot_bus.poll(clock.time_s);
    if (ms % 50 != 0) continue;
    const leash::SensorSnapshot snapshot = robot.io.read_snapshot();
    if (snapshot.gripper.ok()) {
      if (snapshot.gripper.value.holding && run.held_width_m == 0.0F) run.held_width_m = snapshot.gripper.value.width_m;
      run.holding_at_end = snapshot.gripper.value.holding;
    }
    const leash::ControllerCommand command = controller->step(snapshot);
    robot.io.apply(command);
    if (command.safety_stop != leash::SafetyStop::none && run.moving_steps > 0) ++run.stops_after_first_move;
    if (command.wheels.left_radps != 0.0F || command.wheels.right_radps != 0.0F) ++run.moving_steps;
  }
  std::filesystem::remove(path);
  run.rounds = sim_bridge.rounds();
  run.corrections = sim_bridge.corrections();
  run.bridge_counters = sim_bridge.counters();
  run.place_cells = controller->navigator().network().place_cells.size();
  run.camera_frames = camera.counters().delivered;
  run.decode_errors = bridge_bus.rx.decode_errors + robot_bus.rx.decode_errors;
  run.unknown_ids = robot_bus.rx.unknown_id;
  return run;
}

}  // namespace

TEST_CASE("The controller on CAN drivers is taught one lap of the circuit through the bridge") {
  bridge::CanBridgeParameters parameters;
  parameters.circuit.radius_m = 0.6F;
  const BridgeRun run = run_until_first_round(parameters, 150.0);
  REQUIRE(run.rounds.size() == 1);
  CHECK(std::string(run.rounds[0].object) == "none");
  CHECK(run.rounds[0].corrections >= 1);
  CHECK(run.place_cells >= 1);
  CHECK(run.moving_steps > 0);
  // In virtual time every frame comes on time, so once every device has reported nothing stops the robot (in the
  // VM, a starved vCPU delays frames: docs/can/bridge.md).
  CHECK(run.stops_after_first_move == 0);
  CHECK(run.camera_frames > 0);
  CHECK(run.bridge_counters.slipped_s == 0.0);
  CHECK(run.bridge_counters.pan_commands > 0);
  CHECK(run.decode_errors == 0);
  CHECK(run.unknown_ids == 0);
  WARN("lap in " << run.rounds[0].sim_time_s << " s of sim time, " << run.rounds[0].corrections << " corrections, "
                 << run.place_cells << " place cells, " << run.moving_steps << " moving steps");
}

TEST_CASE("A circuit taught in SIL is driven through the bridge from its memory with no more corrections than SIL") {
  const auto memory = taught_in_sil();
  // The simulator's own first lap from the memory, from the start pose at standstill as on a robot: the measure to
  // meet. Its reproduction laps right after teaching start on the circle, moving, and need fewer.
  const leash::sim::RoundReport sil_lap = sil_circuit(memory.get())->run_round();
  REQUIRE(sil_lap.completed);
  bridge::CanBridgeParameters parameters;
  parameters.circuit.radius_m = 0.6F;
  const BridgeRun from_memory = run_until_first_round(parameters, 150.0, memory.get());
  const BridgeRun from_scratch = run_until_first_round(parameters, 150.0);
  REQUIRE(from_memory.rounds.size() == 1);
  REQUIRE(from_scratch.rounds.size() == 1);
  CHECK(from_memory.rounds[0].corrections <= sil_lap.corrections);
  CHECK(from_memory.rounds[0].corrections < from_scratch.rounds[0].corrections);
  CHECK(from_memory.stops_after_first_move == 0);
  WARN("SIL's memory, " << memory->place_cells.size() << " place cells: first lap " << sil_lap.corrections
                        << " corrections in SIL, " << from_memory.rounds[0].corrections << " through the bridge ("
                        << from_memory.place_cells << " place cells after); from scratch through the bridge "
                        << from_scratch.rounds[0].corrections);
}

TEST_CASE("A pick-and-place round through the bridge closes the gripper on the small object and opens it") {
  bridge::CanBridgeParameters parameters;
  parameters.kind = leash::sim::ScenarioKind::pick_and_place;
  const BridgeRun run = run_until_first_round(parameters, 200.0);
  REQUIRE(run.rounds.size() == 1);
  CHECK(std::string(run.rounds[0].object) == "small");
  // Close at P, open at A: the teacher's buttons crossed as Joystick frames, the controller's commands as
  // Gripper_Command frames, and the jaws' state came back as Gripper_Status.
  CHECK(run.bridge_counters.gripper_commands >= 2);
  CHECK(run.held_width_m == Approx(0.03).margin(0.002));  // the small object's width (GripperParameters)
  CHECK_FALSE(run.holding_at_end);
  CHECK(run.place_cells >= 1);
  CHECK(run.decode_errors == 0);
  WARN("pick-and-place round in " << run.rounds[0].sim_time_s << " s of sim time, " << run.rounds[0].corrections
                                  << " corrections, " << run.bridge_counters.gripper_commands
                                  << " gripper commands");
}

TEST_CASE("The bridge refuses a tick or a period that is not positive") {
  const leash::sim::WorldLoad world = fig4();
  REQUIRE(world.ok());
  leash::test::FakeCanBus bus;
  bridge::CanBridgeParameters zero_tick;
  zero_tick.physics_tick_s = 0.0;
  CHECK_THROWS_AS(bridge::CanBridge(bus, world.world(), zero_tick, 0.0, nullptr), std::invalid_argument);
  bridge::CanBridgeParameters nan_period;
  nan_period.teacher_period_s = std::nan("");
  CHECK_THROWS_AS(bridge::CanBridge(bus, world.world(), nan_period, 0.0, nullptr), std::invalid_argument);
}
