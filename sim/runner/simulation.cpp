#include "sim/runner/simulation.hpp"

namespace leash::sim {

Simulation::Simulation(const WorldDescription& world, const SimulationParameters& parameters)
    : parameters_(parameters),
      robot_(world, parameters.devices),
      controller_(std::make_unique<RobotController>(parameters.controller)) {}

void Simulation::set_joystick(float turn_axis, GripperAction press) {
  robot_.set_joystick(turn_axis, press, parameters_.controller.teaching);
}

void Simulation::step() {
  hal::RobotIo& io = robot_.io();
  snapshot_ = io.read_snapshot();
  command_ = controller_->step(snapshot_);
  io.apply(command_);
  if (hold_wheels_) robot_.wheels().stop();
  const double tick_s = parameters_.control_period_s / parameters_.physics_ticks_per_control;
  for (int tick = 0; tick < parameters_.physics_ticks_per_control; ++tick) robot_.tick(tick_s);
}

std::unique_ptr<Simulation> simulation_at(const WorldDescription& world, const SimulationParameters& parameters,
                                          const Network<DefaultCapacity>& network, const Pose2D& start) {
  WorldDescription moved = world;
  moved.start = {start.x_m, start.y_m, start.heading_rad};
  auto simulation = std::make_unique<Simulation>(moved, parameters);
  simulation->mutable_controller().mutable_navigator().load_network(network);
  return simulation;
}

}  // namespace leash::sim
