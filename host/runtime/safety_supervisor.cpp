#include "host/runtime/safety_supervisor.hpp"

#include <array>

namespace leash::runtime {
namespace {

struct Rule {
  bool (*holds)(const SupervisorConditions&, const SupervisorParameters&);
  SupervisorState state;
  MotorAction motors;
  bool latched;
};

/// The table of safety_supervisor.hpp, highest priority first.
constexpr std::array<Rule, 4> kRules{{
    {[](const SupervisorConditions& c, const SupervisorParameters& p) { return c.loop_age_s > p.stall_after_s; },
     SupervisorState::loop_stalled, MotorAction::estop, true},
    {[](const SupervisorConditions& c, const SupervisorParameters&) { return c.motor_error; },
     SupervisorState::motor_fault, MotorAction::idle, true},
    {[](const SupervisorConditions& c, const SupervisorParameters&) { return !c.sensors_ok; },
     SupervisorState::sensor_stop, MotorAction::hold_zero, false},
    {[](const SupervisorConditions& c, const SupervisorParameters&) { return c.teaching && !c.joystick_ok; },
     SupervisorState::teacher_lost, MotorAction::hold_zero, false},
}};

const Rule* rule_of(SupervisorState state) {
  for (const Rule& rule : kRules) {
    if (rule.state == state) return &rule;
  }
  return nullptr;
}

}  // namespace

const char* to_string(SupervisorState state) {
  switch (state) {
    case SupervisorState::starting: return "starting";
    case SupervisorState::running: return "running";
    case SupervisorState::sensor_stop: return "sensor_stop";
    case SupervisorState::teacher_lost: return "teacher_lost";
    case SupervisorState::motor_fault: return "motor_fault";
    case SupervisorState::loop_stalled: return "loop_stalled";
  }
  return "unknown";
}

const char* to_string(MotorAction action) {
  switch (action) {
    case MotorAction::drive: return "drive";
    case MotorAction::hold_zero: return "hold_zero";
    case MotorAction::idle: return "idle";
    case MotorAction::estop: return "estop";
  }
  return "unknown";
}

SupervisorOutput SafetySupervisor::update(const SupervisorConditions& conditions, double now_s) {
  const Rule* first = nullptr;  // the highest row whose condition holds
  for (const Rule& rule : kRules) {
    if (rule.holds(conditions, parameters_)) {
      first = &rule;
      break;
    }
  }
  const Rule* current = rule_of(state_);
  if (current != nullptr && current->latched) {
    // A latched state gives way only to a higher row, or to the operator's reset once its cause is gone; then the
    // robot starts over.
    if (first != nullptr && first < current) {
      state_ = first->state;
      return {state_, first->motors};
    }
    if (!conditions.reset_requested || current->holds(conditions, parameters_)) return {state_, current->motors};
    state_ = SupervisorState::starting;
  }
  if (first != nullptr) {
    state_ = first->state;
    good_since_known_ = false;
    return {state_, first->motors};
  }
  if (state_ == SupervisorState::running) return {state_, MotorAction::drive};
  if (!good_since_known_) {
    good_since_known_ = true;
    good_since_s_ = now_s;
  }
  if (now_s - good_since_s_ >= parameters_.recover_after_s) {
    state_ = SupervisorState::running;
    return {state_, MotorAction::drive};
  }
  return {state_, MotorAction::hold_zero};
}

}  // namespace leash::runtime
