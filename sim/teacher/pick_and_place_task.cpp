#include "sim/teacher/pick_and_place_task.hpp"

#include <cmath>

#include "firmware/common/angles.hpp"

namespace leash::sim {

PickAndPlaceTask::PickAndPlaceTask(const WorldDescription& world, const PickAndPlaceParameters& parameters)
    : parameters_(parameters) {
  const Block* pick = world.block(parameters.pick_block);
  const Block* small_drop = world.block(parameters.small_drop_block);
  const Block* big_drop = world.block(parameters.big_drop_block);
  valid_ = pick != nullptr && small_drop != nullptr && big_drop != nullptr;
  if (!valid_) return;
  pick_ = {pick->x_m, pick->y_m};
  small_drop_ = {small_drop->x_m, small_drop->y_m};
  big_drop_ = {big_drop->x_m, big_drop->y_m};
}

const PickAndPlaceTask::Place& PickAndPlaceTask::target() const {
  if (phase_ != PickAndPlacePhase::to_drop) return pick_;
  return object_ == ObjectSize::small ? small_drop_ : big_drop_;
}

Guidance PickAndPlaceTask::update(const Pose2D& pose, double time_s, ObjectSize next_object) {
  Guidance guidance;
  const Place& place = target();
  const float dx_m = place.x_m - pose.x_m;
  const float dy_m = place.y_m - pose.y_m;
  guidance.desired_heading_rad = wrap_to_two_pi(std::atan2(dy_m, dx_m));
  if (std::hypot(dx_m, dy_m) > parameters_.arrival_distance_m) {
    arrived_ = false;
    return guidance;
  }
  if (!arrived_) {
    arrived_ = true;
    arrived_since_s_ = time_s;
    if (phase_ == PickAndPlacePhase::to_return) {
      guidance.round_completed = true;
      ++rounds_completed_;
      phase_ = PickAndPlacePhase::to_pick;
    }
  }
  if (time_s - arrived_since_s_ < parameters_.dwell_s) return guidance;

  // Act at the place, then head for the next one (the new target takes effect on the next update).
  if (phase_ == PickAndPlacePhase::to_pick) {
    object_ = next_object;
    guidance.press = object_ == ObjectSize::small ? GripperAction::close_small : GripperAction::close_big;
    phase_ = PickAndPlacePhase::to_drop;
  } else {
    guidance.press = GripperAction::open;
    phase_ = PickAndPlacePhase::to_return;
  }
  arrived_ = false;
  return guidance;
}

}  // namespace leash::sim
