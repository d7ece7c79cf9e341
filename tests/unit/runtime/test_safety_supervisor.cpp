// The safety supervisor's table, row by row: priorities, latching, recovery after a quiet time.
#include <catch2/catch.hpp>

#include "host/runtime/safety_supervisor.hpp"

using namespace leash::runtime;

namespace {

SupervisorConditions all_good() {
  SupervisorConditions conditions;
  conditions.sensors_ok = true;
  conditions.joystick_ok = true;
  conditions.loop_age_s = 0.05;
  return conditions;
}

/// A supervisor driven with good conditions until it runs (recover_after_s 0.5 s).
SafetySupervisor running_supervisor(double& time_s) {
  SafetySupervisor supervisor;
  for (time_s = 0.0; time_s <= 0.6; time_s += 0.05) supervisor.update(all_good(), time_s);
  REQUIRE(supervisor.state() == SupervisorState::running);
  return supervisor;
}

}  // namespace

TEST_CASE("the supervisor starts stopped and drives only after half a second of good conditions") {
  SafetySupervisor supervisor;
  CHECK(supervisor.update(all_good(), 0.0).motors == MotorAction::hold_zero);
  CHECK(supervisor.update(all_good(), 0.45).state == SupervisorState::starting);
  const SupervisorOutput output = supervisor.update(all_good(), 0.5);
  CHECK(output.state == SupervisorState::running);
  CHECK(output.motors == MotorAction::drive);
}

TEST_CASE("each condition of the table leads to its state and motor action") {
  struct Row {
    const char* what;
    void (*spoil)(SupervisorConditions&);
    SupervisorState state;
    MotorAction motors;
  };
  const Row rows[] = {
      {"stalled loop", [](SupervisorConditions& c) { c.loop_age_s = 0.2; }, SupervisorState::loop_stalled,
       MotorAction::estop},
      {"motor error", [](SupervisorConditions& c) { c.motor_error = true; }, SupervisorState::motor_fault,
       MotorAction::idle},
      {"sensor not ok", [](SupervisorConditions& c) { c.sensors_ok = false; }, SupervisorState::sensor_stop,
       MotorAction::hold_zero},
      {"joystick lost while teaching",
       [](SupervisorConditions& c) {
         c.teaching = true;
         c.joystick_ok = false;
       },
       SupervisorState::teacher_lost, MotorAction::hold_zero},
  };
  for (const Row& row : rows) {
    INFO(row.what);
    double time_s = 0.0;
    SafetySupervisor supervisor = running_supervisor(time_s);
    SupervisorConditions conditions = all_good();
    row.spoil(conditions);
    const SupervisorOutput output = supervisor.update(conditions, time_s);
    CHECK(output.state == row.state);
    CHECK(output.motors == row.motors);
  }
  // A lost joystick outside teaching is no reason to stop.
  double time_s = 0.0;
  SafetySupervisor supervisor = running_supervisor(time_s);
  SupervisorConditions untaught = all_good();
  untaught.joystick_ok = false;
  CHECK(supervisor.update(untaught, time_s).motors == MotorAction::drive);
}

TEST_CASE("the higher row wins when several conditions hold") {
  double time_s = 0.0;
  SafetySupervisor supervisor = running_supervisor(time_s);
  SupervisorConditions conditions = all_good();
  conditions.sensors_ok = false;
  conditions.motor_error = true;
  CHECK(supervisor.update(conditions, time_s).state == SupervisorState::motor_fault);
  conditions.loop_age_s = 1.0;
  CHECK(supervisor.update(conditions, time_s).state == SupervisorState::loop_stalled);
}

TEST_CASE("a sensor stop recovers by itself once the sensors have been ok for half a second") {
  double time_s = 0.0;
  SafetySupervisor supervisor = running_supervisor(time_s);
  SupervisorConditions bad = all_good();
  bad.sensors_ok = false;
  supervisor.update(bad, time_s);
  // One good sample, then bad again: the quiet time starts over.
  CHECK(supervisor.update(all_good(), time_s + 0.1).state == SupervisorState::sensor_stop);
  supervisor.update(bad, time_s + 0.2);
  CHECK(supervisor.update(all_good(), time_s + 0.3).motors == MotorAction::hold_zero);
  CHECK(supervisor.update(all_good(), time_s + 0.7).motors == MotorAction::hold_zero);
  CHECK(supervisor.update(all_good(), time_s + 0.8).motors == MotorAction::drive);
}

TEST_CASE("a stalled loop and a motor fault latch until a reset with their cause gone") {
  for (const bool stall : {true, false}) {
    INFO((stall ? "stall" : "motor fault"));
    double time_s = 0.0;
    SafetySupervisor supervisor = running_supervisor(time_s);
    SupervisorConditions bad = all_good();
    if (stall) {
      bad.loop_age_s = 0.3;
    } else {
      bad.motor_error = true;
    }
    const SupervisorState latched = supervisor.update(bad, time_s).state;
    // The cause is gone, but nobody reset it: still stopped, for as long as it takes.
    for (int step = 1; step <= 40; ++step) CHECK(supervisor.update(all_good(), time_s + 0.05 * step).state == latched);
    // A reset while the cause is still there changes nothing.
    bad.reset_requested = true;
    CHECK(supervisor.update(bad, time_s + 2.1).state == latched);
    // A reset with the cause gone starts over: stopped for the quiet time, then driving.
    SupervisorConditions reset = all_good();
    reset.reset_requested = true;
    CHECK(supervisor.update(reset, time_s + 2.2).state == SupervisorState::starting);
    CHECK(supervisor.update(all_good(), time_s + 2.5).motors == MotorAction::hold_zero);
    CHECK(supervisor.update(all_good(), time_s + 2.75).motors == MotorAction::drive);
  }
}

TEST_CASE("every state and action has a name") {
  CHECK(std::string(to_string(SupervisorState::loop_stalled)) == "loop_stalled");
  CHECK(std::string(to_string(SupervisorState::teacher_lost)) == "teacher_lost");
  CHECK(std::string(to_string(MotorAction::estop)) == "estop");
  CHECK(std::string(to_string(MotorAction::hold_zero)) == "hold_zero");
}
