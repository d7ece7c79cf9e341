#include "sim/teacher/pick_and_place_task.hpp"

#include <cmath>

#include "firmware/common/angles.hpp"

namespace leash::sim {

const char* to_string(ObjectSize object) { return object == ObjectSize::small ? "small" : "big"; }

const char* to_string(PickAndPlacePhase phase) {
  switch (phase) {
    case PickAndPlacePhase::to_pick: return "to_pick";
    case PickAndPlacePhase::to_drop: return "to_drop";
    case PickAndPlacePhase::to_return: return "to_return";
  }
  return "unknown";
}

PickAndPlaceTask::PickAndPlaceTask(const WorldDescription& world, const PickAndPlaceParameters& parameters)
    : parameters_(parameters), routes_(world.routes), route_(parameters.route), detour_(world.blocks, parameters.detour) {
  const Block* pick = world.block(parameters.pick_block);
  const Block* small_drop = world.block(parameters.small_drop_block);
  const Block* big_drop = world.block(parameters.big_drop_block);
  valid_ = pick != nullptr && small_drop != nullptr && big_drop != nullptr;
  if (!valid_) return;
  pick_ = {pick->name, {pick->x_m, pick->y_m}};
  small_drop_ = {small_drop->name, {small_drop->x_m, small_drop->y_m}};
  big_drop_ = {big_drop->name, {big_drop->x_m, big_drop->y_m}};
}

const PickAndPlaceTask::Place& PickAndPlaceTask::target() const {
  if (phase_ != PickAndPlacePhase::to_drop) return pick_;
  return object_ == ObjectSize::small ? small_drop_ : big_drop_;
}

void PickAndPlaceTask::start_leg(const Pose2D& pose) {
  const Place& place = target();
  const TeachingRoute* route = find_route(routes_, leg_from_, place.name);
  route_.start({pose.x_m, pose.y_m}, route != nullptr ? route->via : std::vector<FloorPoint>{}, place.centre);
  leg_started_ = true;
}

Guidance PickAndPlaceTask::update(const Pose2D& pose, double time_s, ObjectSize next_object) {
  Guidance guidance;
  if (time_s < handling_until_s_) {
    guidance.desired_heading_rad = pose.heading_rad;  // content while the gripper works
    return guidance;
  }
  if (!leg_started_) start_leg(pose);
  const Place& place = target();
  guidance.desired_heading_rad = detour_.heading_rad(pose, route_.desired_heading_rad(pose), place.name);
  if (parameters_.accept_heading_to_goal) {
    const float to_goal_rad = std::atan2(place.centre.y_m - pose.y_m, place.centre.x_m - pose.x_m);
    guidance.goal_heading_rad = detour_.heading_rad(pose, wrap_to_two_pi(to_goal_rad), place.name);
  }
  guidance.into_block = detour_.runs_into_block(pose, place.name);
  if (guidance.into_block) guidance.overshoot_rad = parameters_.into_block_overshoot_rad;
  if (std::hypot(place.centre.x_m - pose.x_m, place.centre.y_m - pose.y_m) > parameters_.arrival_distance_m) {
    arrived_ = false;
    return guidance;
  }
  if (parameters_.content_at_block) {
    guidance.may_correct = false;
    guidance.goal_heading_rad.reset();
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

  // Act at the place, then head for the next one along its route (the new leg starts on the next update).
  leg_from_ = place.name;
  if (phase_ == PickAndPlacePhase::to_pick) {
    object_ = next_object;
    guidance.press = object_ == ObjectSize::small ? GripperAction::close_small : GripperAction::close_big;
    phase_ = PickAndPlacePhase::to_drop;
  } else {
    guidance.press = GripperAction::open;
    phase_ = PickAndPlacePhase::to_return;
  }
  arrived_ = false;
  leg_started_ = false;
  handling_until_s_ = time_s + parameters_.handling_s;
  return guidance;
}

std::string PickAndPlaceTask::required_blocks(const PickAndPlaceParameters& parameters) {
  return "pick-and-place needs blocks named " + parameters.pick_block + ", " + parameters.small_drop_block + " and " +
         parameters.big_drop_block + " in the world";
}

}  // namespace leash::sim
