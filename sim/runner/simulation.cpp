#include "sim/runner/simulation.hpp"

#include "sim/world/splitmix64.hpp"

namespace leash::sim {

namespace {
/// Independent streams from one seed: the n-th draw of a SplitMix64 seeded with it.
std::uint64_t derived_seed(std::uint64_t seed, int stream) {
  SplitMix64 generator(seed);
  std::uint64_t value = 0;
  for (int i = 0; i <= stream; ++i) value = generator.next();
  return value;
}

SimCameraParameters camera_with_seed(SimCameraParameters camera, std::uint64_t seed) {
  camera.noise_seed = derived_seed(seed, 1);
  return camera;
}
}  // namespace

Simulation::Simulation(const WorldDescription& world, const SimulationParameters& parameters)
    : parameters_(parameters),
      physics_(world, parameters.robot),
      wheels_(physics_.robot(), clock_),
      compass_(physics_.robot(), clock_, derived_seed(parameters.seed, 0), parameters.compass),
      ultrasonic_(physics_.scene(), physics_.robot(), clock_, parameters.ultrasonic),
      pan_servo_(clock_, parameters.pan_servo),
      gripper_(clock_, parameters.gripper),
      joystick_(clock_),
      camera_(physics_.scene(), clock_,
              [this] { return CameraMount{physics_.robot().pose(), pan_servo_.read().value}; },
              camera_with_seed(parameters.camera, parameters.seed)),
      io_{.clock = clock_,
          .compass = compass_,
          .pan_servo = pan_servo_,
          .ultrasonic = ultrasonic_,
          .gripper = gripper_,
          .wheels = wheels_,
          .joystick = joystick_,
          .camera = camera_},
      controller_(std::make_unique<RobotController>(parameters.controller)) {
  camera_.step();  // the exposure due at t = 0
}

void Simulation::set_joystick(float turn_axis, GripperAction press) {
  JoystickState state;
  state.connected = true;
  state.axes[JoystickState::kTurnAxis] = turn_axis;
  const TeachingParameters& teaching = parameters_.controller.teaching;
  switch (press) {
    case GripperAction::hold_current: break;
    case GripperAction::open: state.buttons = 1U << teaching.open_button; break;
    case GripperAction::close_small: state.buttons = 1U << teaching.close_small_button; break;
    case GripperAction::close_big: state.buttons = 1U << teaching.close_big_button; break;
  }
  joystick_.set(state);
}

void Simulation::step() {
  snapshot_ = io_.read_snapshot();
  command_ = controller_->step(snapshot_);
  io_.apply(command_);
  if (hold_wheels_) wheels_.stop();
  const double tick_s = parameters_.control_period_s / parameters_.physics_ticks_per_control;
  for (int tick = 0; tick < parameters_.physics_ticks_per_control; ++tick) {
    physics_.step(static_cast<float>(tick_s));
    clock_.advance(tick_s);
    pan_servo_.step(static_cast<float>(tick_s));
    gripper_.step(static_cast<float>(tick_s));
    camera_.step();
  }
}

}  // namespace leash::sim
