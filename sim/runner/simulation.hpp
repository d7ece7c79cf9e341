#pragma once
// The lockstep runner: the simulator owns the clock and steps physics and the controller in turn, so a run is a
// pure function of the world, the parameters and the seed, bit for bit, and goes as fast as the CPU allows.
//
// One control period (step()):
//   snapshot = devices read at t  ->  command = controller.step(snapshot)  ->  devices commanded
//   -> N physics ticks to t + 1/control_rate (SimRobot::tick: body, clock, pan servo, gripper, camera exposure)
// The teacher (sim/runner/sil_scenario.hpp) sets the joystick before step(). Ground truth (pose()) is for the
// teacher, the figures and the tests; the controller sees only its snapshot.

#include <cstdint>
#include <memory>

#include "firmware/control/controller.hpp"
#include "sim/runner/sim_robot.hpp"

namespace leash::sim {

struct SimulationParameters {
  int physics_ticks_per_control = 10;  ///< 200 Hz physics under the 20 Hz controller
  double control_period_s = 0.05;
  SimRobotParameters devices;          ///< the seed of every random stream, the body and every device
  ControllerParameters controller;
};

class Simulation {
 public:
  using RobotController = Controller<DefaultCapacity>;

  /// Throws std::runtime_error when a wall picture's image cannot be read.
  Simulation(const WorldDescription& world, const SimulationParameters& parameters);

  /// One control period.
  void step();

  /// The teacher's hand on the joystick for the next step: turn axis, and a button held for that step only.
  void set_joystick(float turn_axis, GripperAction press);
  /// Block `block` of the world stands in the room, or not, from the next step on (an occasional obstacle).
  void set_block_present(std::size_t block, bool present) { robot_.set_block_present(block, present); }
  /// Ignore the wheel commands (measurements that need the robot to stand still while the controller runs).
  void hold_wheels(bool hold) { hold_wheels_ = hold; }

  double time_s() const { return robot_.time_s(); }
  Pose2D pose() const { return robot_.pose(); }
  /// Ground truth: times the robot has met a wall or a block since the start.
  std::uint32_t collisions() const { return robot_.collisions(); }
  const ControllerCommand& command() const { return command_; }
  /// What the controller saw in the last step (its camera image pointer is only valid during that step).
  const SensorSnapshot& snapshot() const { return snapshot_; }
  const RobotController& controller() const { return *controller_; }
  RobotController& mutable_controller() { return *controller_; }
  const SimGripper& gripper() const { return robot_.gripper(); }
  const SimCamera& camera() const { return robot_.camera(); }
  const WorldDescription& world() const { return robot_.world(); }
  const SimulationParameters& parameters() const { return parameters_; }

 private:
  SimulationParameters parameters_;
  SimRobot robot_;
  std::unique_ptr<RobotController> controller_;
  SensorSnapshot snapshot_;
  ControllerCommand command_;
  bool hold_wheels_ = false;
};

/// A simulation of `world` with the robot at `start` and `network` loaded, the short-term state fresh: what the
/// measurements on a taught network (probes.hpp) and the teaching excursions (excursion.hpp) start from.
std::unique_ptr<Simulation> simulation_at(const WorldDescription& world, const SimulationParameters& parameters,
                                          const Network<DefaultCapacity>& network, const Pose2D& start);

}  // namespace leash::sim
