#include "sim/devices/sim_gripper.hpp"

#include "sim/devices/move_toward.hpp"

namespace leash::sim {

SimGripper::SimGripper(const hal::Clock& clock, const SimGripperParameters& parameters)
    : clock_(clock),
      parameters_(parameters),
      width_m_(parameters.widths.open_width_m),
      target_m_(parameters.widths.open_width_m) {}

void SimGripper::command(const GripperCommand& command) noexcept {
  switch (command.action) {
    case GripperAction::hold_current:
      return;
    case GripperAction::open:
      target_m_ = parameters_.widths.open_width_m;
      closing_on_object_ = false;
      break;
    case GripperAction::close_small:
      target_m_ = parameters_.widths.small_object_width_m;
      closing_on_object_ = true;
      break;
    case GripperAction::close_big:
      target_m_ = parameters_.widths.big_object_width_m;
      closing_on_object_ = true;
      break;
  }
}

void SimGripper::step(float dt_s) noexcept {
  width_m_ = move_toward(width_m_, target_m_, parameters_.speed_mps * dt_s);
}

Sample<GripperState> SimGripper::read() noexcept {
  // Jaws on the move hold nothing until they stand on the object's width (move_toward lands on it exactly).
  const bool holding = closing_on_object_ && width_m_ == target_m_;
  return {GripperState{width_m_, holding}, clock_.now_s(), SampleStatus::ok};
}

}  // namespace leash::sim
