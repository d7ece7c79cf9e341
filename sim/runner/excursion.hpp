#pragma once
// Teaching from elsewhere: the paper's Fig. 7 basins are right "only in a limited area" because "the robot did not
// start from any location in the environment". On an excursion the teacher sets the robot down away from the
// routes, with the gripper in one state, and lets it go; it corrects it, as in the task, until the robot arrives at
// the block that gripper state should lead to. Each correction recruits couples that point there from where the
// task's routes never went, the way the paper's ref [10] completes an attraction basin.
//
// An excursion runs in a simulation of its own (the teacher carries the robot there), started from the learned
// network, which it returns with what it learned.

#include <cstdint>
#include <vector>

#include "sim/geometry/floor_point.hpp"
#include "sim/runner/simulation.hpp"
#include "sim/teacher/heading_teacher.hpp"
#include "sim/teacher/standing_still.hpp"
#include "sim/teacher/pick_and_place_task.hpp"

namespace leash::sim {

struct ExcursionParameters {
  /// Excursions per gripper state (open, small, big), taken in turn; 0: none.
  int per_gripper_state = 0;
  /// Starts are drawn uniformly over the floor this far inside the walls...
  float wall_clearance_m = 0.7F;
  /// ...and this far from every block's centre: away from the blocks, so the robot has a way to go.
  float block_clearance_m = 1.2F;
  /// The wheels are held this long at the start, while the gripper takes its width (0.7 s travel, 0.2 s to settle)
  /// and the pan sweep takes a first panorama, as a teacher lets go of the robot once it is ready.
  double settle_s = 1.5;
  double max_time_s = 90.0;  ///< an excursion not arrived by then ends unarrived
};

/// A recruitment during an excursion, where it happened: the records of SilScenario take them in order.
struct ExcursionRecruitment {
  bool context = false;       ///< a context (else a couple)
  Pose2D pose;
  int raw_winner = kNone;     ///< for a context: the place cell it encodes
  int copy_of = kNone;        ///< for a couple: the place cell it copies, kNone for a new place cell
  GripperWidthClass gripper = GripperWidthClass::open;  ///< GS at the recruitment
};

struct ExcursionReport {
  Pose2D start;
  GripperWidthClass gripper = GripperWidthClass::open;
  std::uint32_t corrections = 0;
  bool arrived = false;
  double sim_time_s = 0.0;
  std::vector<ExcursionRecruitment> recruitments;
};

/// `count` starts drawn from `seed` over the free floor (ExcursionParameters' clearances), headings uniform.
std::vector<Pose2D> excursion_starts(const WorldDescription& world, const ExcursionParameters& parameters,
                                     std::uint64_t seed, int count);

/// One excursion: the robot at `start` holding what `gripper` says, `network` loaded; the teacher leads it to the
/// block `task` wants for that gripper state (P open, A small, B big), around the others as in the task, until it is
/// within the task's arrival distance. `network` is updated with what the excursion taught.
ExcursionReport run_excursion(const WorldDescription& world, const SimulationParameters& simulation,
                              const HeadingTeacherParameters& teacher, const PickAndPlaceParameters& task,
                              const ExcursionParameters& parameters, Network<DefaultCapacity>& network,
                              const Pose2D& start, GripperWidthClass gripper);

}  // namespace leash::sim
