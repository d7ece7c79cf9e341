#include "host/runtime/control_cycle.hpp"

namespace leash::runtime {
namespace {

/// The supervisor decides what reaches the wheels; the pan servo and the gripper always get the controller's.
void apply(const ControllerCommand& command, MotorAction action, hal::RobotIo& io) {
  switch (action) {
    case MotorAction::drive: io.apply(command); return;
    case MotorAction::hold_zero: {
      ControllerCommand held = command;
      held.wheels = {};
      io.apply(held);
      return;
    }
    case MotorAction::idle:
    case MotorAction::estop:
      // The CAN wheel driver's stop() idles the axes (CanWheelMotorsParameters::estop_on_stop is off): both latched
      // states end with the motors unpowered, which is what estop asks for.
      if (command.gripper.action != GripperAction::hold_current) io.gripper.command(command.gripper);
      io.pan_servo.command(command.pan_servo.angle_rad, command.pan_servo.speed_radps);
      io.wheels.stop();
      return;
  }
}

}  // namespace

ControlCycle::ControlCycle(const RuntimeConfig& config)
    : teaching_(config.control.teaching),
      supervisor_(SupervisorParameters{.stall_after_s = config.control.stall_after_s,
                                       .recover_after_s = config.control.recover_after_s}) {}

CycleOutput ControlCycle::run(RuntimeController& controller, hal::RobotIo& io, const CycleInput& input) {
  CycleOutput out;
  out.snapshot = io.read_snapshot();
  out.command = controller.step(out.snapshot);
  SupervisorConditions conditions;
  conditions.sensors_ok = out.command.safety_stop == SafetyStop::none;
  conditions.motor_error = input.motor_error || out.snapshot.wheels.status == SampleStatus::fault;
  conditions.teaching = teaching_;
  conditions.joystick_ok = out.snapshot.joystick.ok() && out.snapshot.joystick.value.connected;
  conditions.loop_age_s = out.snapshot.time_s - input.last_step_s;
  conditions.reset_requested = input.reset_requested;
  out.supervisor = supervisor_.update(conditions, out.snapshot.time_s);
  apply(out.command, out.supervisor.motors, io);
  return out;
}

}  // namespace leash::runtime
