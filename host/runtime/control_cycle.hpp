#pragma once
// One step of the runtime's control loop, between the bus polls: read the snapshot, step the controller, let the
// supervisor judge, apply what it lets through. Kept apart from the loop's timing, signals and saving so that a test
// can drive it on fake devices and a fake clock.
//
// One safety judge: whether the sensors let the robot move is the firmware's SafetyMonitor's verdict, carried in
// the command (command.safety_stop). The supervisor adds only what the firmware cannot know: the loop's age, the
// motor controllers' errors, the teacher's joystick during a teaching session, the operator's reset. In particular
// an ultrasonic reading too close to measure is the firmware's "blocked ahead" (no forward motion, turning
// allowed), never a stop here: a robot pressed against a block must still turn away on the joystick.

#include "firmware/common/capacity.hpp"
#include "firmware/control/controller.hpp"
#include "firmware/io/command.hpp"
#include "firmware/io/snapshot.hpp"
#include "hal/robot_io.hpp"
#include "host/runtime/runtime_config.hpp"
#include "host/runtime/safety_supervisor.hpp"

namespace leash::runtime {

using RuntimeController = Controller<DefaultCapacity>;

/// What the loop knows besides the snapshot.
struct CycleInput {
  bool motor_error = false;       ///< the backend's axes report an error (RobotDevices::motor_error)
  double last_step_s = 0.0;       ///< when the previous step completed, on the clock the snapshot is stamped by
  bool reset_requested = false;   ///< the operator's SIGUSR2
};

struct CycleOutput {
  SensorSnapshot snapshot;
  ControllerCommand command;       ///< the controller's, before the supervisor
  SupervisorOutput supervisor;     ///< what reached the wheels
};

class ControlCycle {
 public:
  explicit ControlCycle(const RuntimeConfig& config);

  /// Reads `io`, steps `controller` and applies the supervisor's motor action to `io`.
  CycleOutput run(RuntimeController& controller, hal::RobotIo& io, const CycleInput& input);

 private:
  bool teaching_;
  SafetySupervisor supervisor_;
};

}  // namespace leash::runtime
