#pragma once
// The simulated robot without its controller: the Bullet world, the clock and every device of hal/ on it, bound
// into one hal::RobotIo. The lockstep Simulation puts the controller on io(); the CAN bridge (sim/bridge/) puts
// the devices on a CAN bus instead. Both move it on with tick(), so they share one device model, bit for bit.
//
// One tick: body, clock, pan servo, gripper, then the camera's exposure (due frames render at the new instant).

#include <cstdint>

#include "firmware/control/teaching.hpp"
#include "hal/robot_io.hpp"
#include "sim/devices/sim_camera.hpp"
#include "sim/devices/sim_clock.hpp"
#include "sim/devices/sim_compass.hpp"
#include "sim/devices/sim_gripper.hpp"
#include "sim/devices/sim_joystick.hpp"
#include "sim/devices/sim_pan_servo.hpp"
#include "sim/devices/sim_ultrasonic.hpp"
#include "sim/devices/sim_wheel_motors.hpp"
#include "sim/physics/sim_physics.hpp"

namespace leash::sim {

struct SimRobotParameters {
  std::uint64_t seed = 1;  ///< every random stream (compass noise, camera noise, encoder scales) derives from it
  RobotBodyParameters robot;
  SimWheelMotorsParameters wheels;
  SimCompassParameters compass;
  SimUltrasonicParameters ultrasonic;
  SimPanServoParameters pan_servo;
  SimGripperParameters gripper;
  SimCameraParameters camera;
};

class SimRobot {
 public:
  /// Throws std::runtime_error when a wall picture's image cannot be read. Takes the exposure due at t = 0.
  SimRobot(const WorldDescription& world, const SimRobotParameters& parameters);
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  /// Moves the world on by dt_s.
  void tick(double dt_s);
  /// The teacher's hand on the pad: the turn axis, and a button (of `teaching`) held until the next call.
  void set_joystick(float turn_axis, GripperAction press, const TeachingParameters& teaching);

  hal::RobotIo& io() { return io_; }
  double time_s() const { return clock_.now_s(); }
  /// Ground truth: for the teacher, the figures and the tests, never for the controller.
  Pose2D pose() const { return physics_.robot().pose(); }
  const WorldDescription& world() const { return physics_.scene().world(); }
  /// Ground truth: times the body has met a wall or a block since the start (SimPhysics::collisions).
  std::uint32_t collisions() const { return physics_.collisions(); }
  /// An occasional block stands in the room, or not (BulletScene::set_block_present): for bodies, camera and sonar.
  void set_block_present(std::size_t block, bool present) { physics_.scene().set_block_present(block, present); }

  SimWheelMotors& wheels() { return wheels_; }
  SimCompass& compass() { return compass_; }
  SimUltrasonic& ultrasonic() { return ultrasonic_; }
  SimPanServo& pan_servo() { return pan_servo_; }
  SimGripper& gripper() { return gripper_; }
  const SimGripper& gripper() const { return gripper_; }
  SimJoystick& joystick() { return joystick_; }
  SimCamera& camera() { return camera_; }
  const SimCamera& camera() const { return camera_; }

 private:
  SimPhysics physics_;
  SimClock clock_;
  SimWheelMotors wheels_;
  SimCompass compass_;
  SimUltrasonic ultrasonic_;
  SimPanServo pan_servo_;
  SimGripper gripper_;
  SimJoystick joystick_;
  SimCamera camera_;
  hal::RobotIo io_;
};

}  // namespace leash::sim
