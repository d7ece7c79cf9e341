#pragma once
// The paper's second experiment (Sec. III, Fig. 1 and 4): fetch an object at the white block P, drop a small one
// at the red block A and a big one at the blue block B, come back to P. The objects are simulated by the gripper
// state, as in the paper. The teacher heads for the current block; once the robot has stayed at it for a dwell
// time it presses the gripper button (close small / close big at P, open at A or B) and heads for the next.
// Between blocks it follows the world's teaching route for the leg (sim/world/world_description.hpp), or heads
// straight for the block when the world has none, and leads the robot around any other block in the way. A round runs from one pick at P to the arrival back at P; the
// first approach to P is not a round.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/geometry/pose.hpp"
#include "sim/teacher/block_detour.hpp"
#include "sim/teacher/guidance.hpp"
#include "sim/teacher/route_follower.hpp"
#include "sim/world/world_description.hpp"

namespace leash::sim {

enum class ObjectSize : std::uint8_t { small, big };

struct PickAndPlaceParameters {
  std::string pick_block = "P";
  std::string small_drop_block = "A";
  std::string big_drop_block = "B";
  /// At a block when the robot's centre is this close to the block's centre. Block half-size 0.15 m, robot radius
  /// 0.12 m and the controller's stop range 0.2 m put a robot stopped in front of it at about 0.47 m, and that is
  /// where the couples of the next leg are recruited. With 0.6 m their place cell already won in the last 0.15 m
  /// of the approach, where the robot slows down, and turned it away before it had arrived: a correction at the
  /// block, round after round. At 0.8 m the robot has arrived before the next leg's place cell takes over
  /// (docs/experiment-log.md, the seventh round, has both measured).
  float arrival_distance_m = 0.80F;
  /// Stay this long at a block before the gripper button is pressed, counted from the arrival even while the
  /// teacher is still steering: the handling then ends that correction where the robot's heading is, and a couple
  /// recruited in it keeps that heading. A teacher who waited for the correction to end measured worse
  /// (docs/experiment-log.md, tenth round).
  float dwell_s = 1.0F;
  /// After a press, the teacher lets the gripper finish before asking for the next leg, as a teacher watching
  /// the jaws would: they travel 0.07 m at 0.1 m/s, and the controller's gripper state settles 0.2 s after. A
  /// teacher who wanted the turn at once would correct every robot at every block for not knowing yet what it holds.
  float handling_s = 1.0F;
  /// The teacher is also content with a robot heading straight for the leg's goal (Guidance::goal_heading_rad),
  /// not only with one following the route: the route keeps the way out apart from the way back, but a robot
  /// heading for the right block is not going the wrong way.
  bool accept_heading_to_goal = true;
  /// Once the robot has arrived at a block the teacher starts no correction until the button is pressed: the robot
  /// is at the place, and the press comes with the dwell. A correction under way when it arrives goes on until the
  /// robot faces the block, so the couple it recruits keeps a heading that leads there, not one cut off mid-turn.
  /// A robot that drives out of the arrival distance has left, and is steered back.
  bool content_at_block = true;
  /// A correction that keeps the robot off a block goes this far past the right heading (Guidance::overshoot_rad):
  /// one that stops at the way round turns the robot by less than t_E (0.314 rad) and teaches nothing.
  float into_block_overshoot_rad = 0.35F;
  RouteFollowerParameters route;
  BlockDetourParameters detour;
};

enum class PickAndPlacePhase : std::uint8_t { to_pick, to_drop, to_return };

class PickAndPlaceTask {
 public:
  /// Fails (valid() false) when the world lacks one of the three blocks.
  PickAndPlaceTask(const WorldDescription& world, const PickAndPlaceParameters& parameters = {});

  bool valid() const { return valid_; }
  /// Why a task may not be valid: the block names it needs.
  static std::string required_blocks(const PickAndPlaceParameters& parameters);
  /// What the teacher should do now. `next_object` is the size to pick at the next visit to P.
  Guidance update(const Pose2D& pose, double time_s, ObjectSize next_object);

  /// Block `index` of the world stands in the room this round, or not: the teacher leads around it only if it does.
  void set_block_present(std::size_t index, bool present) { detour_.set_present(index, present); }

  PickAndPlacePhase phase() const { return phase_; }
  /// The object held (or to be dropped) in the current round.
  ObjectSize object() const { return object_; }
  int rounds_completed() const { return rounds_completed_; }

 private:
  struct Place {
    std::string name;
    FloorPoint centre;
  };
  const Place& target() const;
  /// Starts the current leg's route from `pose`: from the block just left (none before the first pick) to the target.
  void start_leg(const Pose2D& pose);

  PickAndPlaceParameters parameters_;
  bool valid_ = false;
  Place pick_;
  Place small_drop_;
  Place big_drop_;
  std::vector<TeachingRoute> routes_;
  RouteFollower route_;
  BlockDetour detour_;
  bool leg_started_ = false;
  std::string leg_from_;
  PickAndPlacePhase phase_ = PickAndPlacePhase::to_pick;
  ObjectSize object_ = ObjectSize::small;
  bool arrived_ = false;
  double arrived_since_s_ = 0.0;
  double handling_until_s_ = 0.0;
  int rounds_completed_ = 0;
};

const char* to_string(ObjectSize object);
const char* to_string(PickAndPlacePhase phase);

}  // namespace leash::sim
