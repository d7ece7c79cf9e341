#pragma once
// A scripted-signal teaching scenario: the learning navigator on a kinematic robot in a LandmarkWorld, taught by
// a HeadingTeacher to drive the CircuitTask, lap after lap. No physics and no images: panoramas come straight
// from the world, one per second as the pan sweep would deliver them. Deterministic for a given seed.

#include <cstdint>

#include "firmware/common/angles.hpp"
#include "firmware/control/navigator.hpp"
#include "firmware/control/teaching.hpp"
#include "sim/teacher/circuit_task.hpp"
#include "sim/scripted/landmark_world.hpp"
#include "sim/geometry/pose.hpp"
#include "sim/teacher/heading_teacher.hpp"

namespace leash::sim {

struct ScriptedScenarioParameters {
  LandmarkWorldParameters world;
  CircuitTaskParameters task;
  HeadingTeacherParameters teacher;
  TeachingParameters teaching;
  Pose2D start{4.5F, 3.0F, kPi / 2.0F};  ///< on the default circle, heading counter-clockwise
  float dt_s = 0.05F;                    ///< the controller's 20 Hz
  int steps_per_panorama = 20;           ///< one panorama per second
  float max_lap_time_s = 240.0F;         ///< a lap not done by then counts as failed
};

struct LapResult {
  int lap = 0;
  GripperWidthClass gripper = GripperWidthClass::open;
  std::uint32_t corrections = 0;
  bool completed = false;
  std::size_t place_cells = 0;
  std::size_t contexts = 0;
  std::size_t prototypes = 0;
  double sim_time_s = 0.0;  ///< at the end of the lap
};

/// The navigator for the synthetic landmark world. Its landmarks are recognised exactly, so its place cells answer
/// higher than the camera's (raw winner median 0.69 over ten open-gripper laps, against 0.49 on the Bullet routes)
/// and a place is unknown below a higher level: floor 0.7 (0.6 and 0.8 fail the scripted tests; docs/model.md).
/// It steers by the winner alone, as the paper: these scenarios exist to exercise the action evaluation and the
/// contexts, and steered by the couples near the winner the synthetic circuit is followed with too few wrong
/// actions to exercise them (no context in six laps).
inline NavigatorParameters scripted_navigator_parameters() {
  NavigatorParameters parameters;
  parameters.place_recruitment_floor = 0.7F;
  parameters.steering_blend = 0.0F;
  return parameters;
}

template <class Capacity>
class ScriptedScenario {
 public:
  ScriptedScenario(const ScriptedScenarioParameters& parameters, const NavigatorParameters& navigator)
      : parameters_(parameters),
        world_(parameters.world),
        task_(parameters.task),
        teacher_(parameters.teacher),
        navigator_(navigator),
        pose_(parameters.start) {}

  /// One control step with the gripper in `gripper`.
  void step(GripperWidthClass gripper) {
    const bool panorama_due = steps_ % static_cast<std::uint64_t>(parameters_.steps_per_panorama) == 0;
    if (panorama_due) world_.render(pose_, steps_, panorama_);
    const float desired_rad = task_.desired_heading_rad(pose_, gripper);
    NavigatorInput input;
    input.time_s = time_s_;
    input.heading_rad = pose_.heading_rad;
    input.range_m = world_.range_ahead_m(pose_);
    input.gripper = gripper;
    input.teacher = teacher_turn(teacher_.turn_axis(pose_.heading_rad, desired_rad, time_s_), parameters_.teaching);
    const Motion motion = navigator_.step(input, panorama_due ? &panorama_ : nullptr);
    pose_ = integrate(pose_, motion, parameters_.dt_s);
    time_s_ += parameters_.dt_s;
    ++steps_;
  }

  /// Drives until the robot has gone once around the circle in the task's direction for `gripper`.
  LapResult run_lap(GripperWidthClass gripper) {
    return run_lap(gripper, [](const Navigator<Capacity>&) {});
  }

  /// The same, calling `on_step(navigator)` after every step (tests watch the model's state with it).
  template <typename OnStep>
  LapResult run_lap(GripperWidthClass gripper, OnStep&& on_step) {
    LapResult result;
    result.lap = ++laps_;
    result.gripper = gripper;
    const std::uint32_t corrections_before = teacher_.corrections();
    const double end_s = time_s_ + parameters_.max_lap_time_s;
    task_.restart_round();
    task_.update(pose_, gripper);
    bool completed = false;
    while (!completed && time_s_ < end_s) {
      step(gripper);
      on_step(navigator_);
      completed = task_.update(pose_, gripper).round_completed;
    }
    result.completed = completed;
    result.corrections = teacher_.corrections() - corrections_before;
    result.place_cells = navigator_.network().place_cells.size();
    result.contexts = navigator_.network().contexts.size();
    result.prototypes = navigator_.network().landmarks.size();
    result.sim_time_s = time_s_;
    return result;
  }

  const Navigator<Capacity>& navigator() const { return navigator_; }
  const Pose2D& pose() const { return pose_; }
  const LandmarkWorld& world() const { return world_; }
  const CircuitTask& task() const { return task_; }
  const HeadingTeacher& teacher() const { return teacher_; }
  double time_s() const { return time_s_; }

 private:
  ScriptedScenarioParameters parameters_;
  LandmarkWorld world_;
  CircuitTask task_;
  HeadingTeacher teacher_;
  Navigator<Capacity> navigator_;
  Panorama<Capacity> panorama_;
  Pose2D pose_;
  double time_s_ = 0.0;
  std::uint64_t steps_ = 0;
  int laps_ = 0;
};

}  // namespace leash::sim
