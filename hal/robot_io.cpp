#include "hal/robot_io.hpp"

namespace leash::hal {

SensorSnapshot RobotIo::read_snapshot() {
  SensorSnapshot snapshot;
  snapshot.compass_heading_rad = compass.read();
  snapshot.pan_servo = pan_servo.read();
  snapshot.ultrasonic_range_m = ultrasonic.read();
  snapshot.gripper = gripper.read();
  snapshot.wheels = wheels.read();
  snapshot.joystick = joystick.read();
  snapshot.camera = camera.read();
  snapshot.time_s = clock.now_s();
  return snapshot;
}

void RobotIo::apply(const ControllerCommand& command) {
  // The controller already zeroes the speeds on a safety stop; stop() still replaces them so the driver halts
  // the wheels its own most direct way, whatever the speeds say.
  if (command.safety_stop != SafetyStop::none) {
    wheels.stop();
  } else {
    wheels.command(command.wheels.left_radps, command.wheels.right_radps);
  }
  // hold_current carries no target width; sending it every step would only load the bus.
  if (command.gripper.action != GripperAction::hold_current) gripper.command(command.gripper);
  pan_servo.command(command.pan_servo.angle_rad, command.pan_servo.speed_radps);
}

}  // namespace leash::hal
