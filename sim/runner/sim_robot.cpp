#include "sim/runner/sim_robot.hpp"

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

SimRobot::SimRobot(const WorldDescription& world, const SimRobotParameters& parameters)
    : physics_(world, parameters.robot),
      wheels_(physics_.robot(), clock_, derived_seed(parameters.seed, 2), parameters.wheels),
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
          .camera = camera_} {
  camera_.step();  // the exposure due at t = 0
}

void SimRobot::set_joystick(float turn_axis, GripperAction press, const TeachingParameters& teaching) {
  JoystickState state;
  state.connected = true;
  state.axes[JoystickState::kTurnAxis] = turn_axis;
  switch (press) {
    case GripperAction::hold_current: break;
    case GripperAction::open: state.buttons = 1U << teaching.open_button; break;
    case GripperAction::close_small: state.buttons = 1U << teaching.close_small_button; break;
    case GripperAction::close_big: state.buttons = 1U << teaching.close_big_button; break;
  }
  joystick_.set(state);
}

void SimRobot::tick(double dt_s) {
  physics_.step(static_cast<float>(dt_s));
  clock_.advance(dt_s);
  pan_servo_.step(static_cast<float>(dt_s));
  gripper_.step(static_cast<float>(dt_s));
  camera_.step();
}

}  // namespace leash::sim
