#include "sim/runner/excursion.hpp"

#include <cmath>
#include <string>

#include "firmware/common/angles.hpp"
#include "sim/teacher/block_detour.hpp"
#include "sim/world/splitmix64.hpp"

namespace leash::sim {

namespace {

// XORed into the run's seed: the excursions' own stream of starts, apart from the devices' and the teacher's.
constexpr std::uint64_t kStartStream = 0xE5C0A51A7A575EEDULL;
constexpr int kStartDrawsPerStart = 1000;  ///< a room with no free floor gives fewer starts, not a hang

const std::string& target_block(const PickAndPlaceParameters& task, GripperWidthClass gripper) {
  switch (gripper) {
    case GripperWidthClass::open: return task.pick_block;
    case GripperWidthClass::small_object: return task.small_drop_block;
    case GripperWidthClass::big_object: return task.big_drop_block;
  }
  return task.pick_block;
}

GripperAction button_for(GripperWidthClass gripper) {
  switch (gripper) {
    case GripperWidthClass::open: return GripperAction::open;
    case GripperWidthClass::small_object: return GripperAction::close_small;
    case GripperWidthClass::big_object: return GripperAction::close_big;
  }
  return GripperAction::open;
}

}  // namespace

std::vector<Pose2D> excursion_starts(const WorldDescription& world, const ExcursionParameters& parameters,
                                     std::uint64_t seed, int count) {
  SplitMix64 draws(seed ^ kStartStream);
  std::vector<Pose2D> starts;
  for (int attempt = 0; attempt < count * kStartDrawsPerStart && static_cast<int>(starts.size()) < count; ++attempt) {
    const auto x_m = static_cast<float>(draws.uniform(0.0, world.room_width_m));
    const auto y_m = static_cast<float>(draws.uniform(0.0, world.room_depth_m));
    const auto heading_rad = static_cast<float>(draws.uniform(0.0, kTwoPi));
    if (world.free_spot(x_m, y_m, parameters.wall_clearance_m, parameters.block_clearance_m)) {
      starts.push_back({x_m, y_m, heading_rad});
    }
  }
  return starts;
}

ExcursionReport run_excursion(const WorldDescription& world, const SimulationParameters& simulation,
                              const HeadingTeacherParameters& teacher_parameters, const PickAndPlaceParameters& task,
                              const ExcursionParameters& parameters, Network<DefaultCapacity>& network,
                              const Pose2D& start, GripperWidthClass gripper) {
  ExcursionReport report;
  report.start = start;
  report.gripper = gripper;
  const std::string& target_name = target_block(task, gripper);
  const Block* target = world.block(target_name);
  if (target == nullptr) return report;

  auto excursion = simulation_at(world, simulation, network, start);
  HeadingTeacher teacher(teacher_parameters);
  StandingStill standing_still;
  const BlockDetour detour(world.blocks, task.detour);
  excursion->set_joystick(0.0F, button_for(gripper));
  excursion->hold_wheels(true);
  while (excursion->time_s() < parameters.settle_s) {
    excursion->step();
    excursion->set_joystick(0.0F, GripperAction::hold_current);
  }
  excursion->hold_wheels(false);
  while (excursion->time_s() < parameters.max_time_s) {
    const Pose2D pose = excursion->pose();
    if (std::hypot(target->x_m - pose.x_m, target->y_m - pose.y_m) < task.arrival_distance_m) {
      report.arrived = true;
      break;
    }
    const float to_target_rad = wrap_to_two_pi(std::atan2(target->y_m - pose.y_m, target->x_m - pose.x_m));
    const float desired_rad = detour.heading_rad(pose, to_target_rad, target_name);
    const bool standing = standing_still.update(pose, excursion->time_s());
    const bool into_block = detour.runs_into_block(pose, target_name);
    excursion->set_joystick(teacher.turn_axis(pose.heading_rad, desired_rad, excursion->time_s(), true,
                                              standing || into_block,
                                              into_block ? task.into_block_overshoot_rad : 0.0F),
                            GripperAction::hold_current);
    excursion->step();
    const NavigatorState& state = excursion->controller().navigator().state();
    if (state.recruited_place_cell != kNone) {
      report.recruitments.push_back({false, excursion->pose(), kNone, state.recruited_copy_of, state.gripper});
    }
    if (state.evaluation.context.recruited) {
      report.recruitments.push_back({true, excursion->pose(), state.raw_winner, kNone, state.gripper});
    }
  }
  report.corrections = teacher.corrections();
  report.sim_time_s = excursion->time_s();
  network = excursion->controller().navigator().network();
  return report;
}

}  // namespace leash::sim
