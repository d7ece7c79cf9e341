#pragma once
// The onboard runtime's safety supervisor (issue 6): a pure, table-driven state machine. Conditions and the time
// come in, the state and what the motors must do go out; it reads no clock and touches no device, so every row of
// its table is a unit test.
//
// The table, highest priority first (the first row whose condition holds decides):
//
//   condition                                   state          motors     leaves when
//   control loop older than stall_after_s       loop_stalled   estop      reset requested, loop running again
//   a motor controller reports an error         motor_fault    idle       reset requested, error cleared
//   the controller stops on a sensor            sensor_stop    hold_zero  sensors ok for recover_after_s
//   teaching, and the joystick lost             teacher_lost   hold_zero  joystick back for recover_after_s
//   (none)                                      running        drive      -
//
// The first two latch: a stalled loop or a motor fault means something is wrong that an operator should look at,
// so the robot does not drive off again by itself when the symptom goes away. The others recover on their own once
// the condition has been gone for recover_after_s, so a single late sample does not make the robot lurch.
// `starting` is where it begins and where a reset goes: it drives only after recover_after_s of good conditions.

#include <cstdint>

namespace leash::runtime {

enum class SupervisorState : std::uint8_t { starting, running, sensor_stop, teacher_lost, motor_fault, loop_stalled };
enum class MotorAction : std::uint8_t {
  drive,      ///< the controller's wheel command goes through
  hold_zero,  ///< zero velocity, axes kept in closed loop (quick to resume)
  idle,       ///< axes put in idle
  estop,      ///< the motor controllers' emergency stop
};

const char* to_string(SupervisorState state);
const char* to_string(MotorAction action);

struct SupervisorConditions {
  /// The controller's SafetyMonitor let the robot move (command.safety_stop is none): the one judge of the sensors
  /// (host/runtime/control_cycle.hpp), so an ultrasonic too close to measure is "blocked ahead", not a stop.
  bool sensors_ok = false;
  bool motor_error = false;      ///< an axis reports an error
  bool teaching = false;         ///< a teaching session is on: the teacher's joystick is required
  bool joystick_ok = false;      ///< the joystick sample is ok and it is connected
  double loop_age_s = 0.0;       ///< since the control loop last completed a step
  bool reset_requested = false;  ///< the operator asks to leave a latched state
};

struct SupervisorParameters {
  double stall_after_s = 0.15;    ///< three periods at 20 Hz
  double recover_after_s = 0.5;   ///< good conditions this long before driving again
};

struct SupervisorOutput {
  SupervisorState state = SupervisorState::starting;
  MotorAction motors = MotorAction::hold_zero;
};

class SafetySupervisor {
 public:
  explicit SafetySupervisor(const SupervisorParameters& parameters = {}) : parameters_(parameters) {}

  SupervisorOutput update(const SupervisorConditions& conditions, double now_s);
  SupervisorState state() const { return state_; }

 private:
  SupervisorParameters parameters_;
  SupervisorState state_ = SupervisorState::starting;
  bool good_since_known_ = false;
  double good_since_s_ = 0.0;
};

}  // namespace leash::runtime
