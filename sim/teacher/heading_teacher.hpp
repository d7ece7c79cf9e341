#pragma once
// A teacher on the leash, as a program: it knows the right heading (from the task and the true pose). When the robot
// heads wrong by more than a threshold for longer than a reaction time, it deflects the joystick toward the right
// heading and holds it until the robot is aligned again. Each deflection is one correction. Like a patient human
// teacher, it does not count the time the robot spends already turning toward the right heading, and a robot
// making a U-turn on its own is not heading wrong whichever way it turns. Scripted, it is the same at every
// correction; varied (TeacherVariability), each correction has its own threshold and reaction time and the hand on
// the joystick is not quite steady, as a human's. A robot standing still (StandingStill) is corrected beyond a
// smaller error: it will not put itself right, and a human would not wait for it to. So is a robot about to run
// into a block the sonar does not see (Guidance::into_block): a human would not let it.

#include <cstdint>
#include <optional>

#include "sim/world/splitmix64.hpp"

namespace leash::sim {

/// Bounds of a value drawn uniformly, both included; `min` <= `max`.
struct DrawRange {
  float min = 0.0F;
  float max = 0.0F;
};

/// A teacher as a human is. The default ranges are a patient human's, and hold the scripted 0.6 rad and 1 s.
struct TeacherVariability {
  DrawRange reaction_time_s{0.5F, 2.0F};     ///< each correction waits this long, drawn in the range
  DrawRange correct_above_rad{0.4F, 0.9F};   ///< each correction starts beyond this error (23-52 degrees)
  /// Standard deviation of the tremor added to the turn axis while correcting, which stays within [-1, 1]. Uniform,
  /// within +-sqrt(3) times it (+-0.087 at 0.05): a hand's tremor is bounded, as a normal law is not.
  float joystick_noise = 0.05F;
  /// The run's seed (leash_sil --seed). The teacher draws from it XOR constants of its own, streams apart from the
  /// devices' noise (seeded from SplitMix64(seed)'s outputs, sim_robot.cpp).
  std::uint64_t seed = 1;
};

struct HeadingTeacherParameters {
  /// Start correcting beyond this heading error (about 34 degrees)...
  float correct_above_rad = 0.6F;
  /// ...once it has lasted this long. A stricter teacher (0.45 rad, 0.5 s) corrected the robot at route corners
  /// half a second before the next couple would have turned it: corrections in which nothing is wrong enough to
  /// learn (Eq. 3 never fires), back every round (docs/experiment-log.md).
  float reaction_time_s = 1.0F;
  float release_below_rad = 0.08F;   ///< release the joystick once aligned within this
  float deflection = 0.8F;           ///< joystick turn axis while correcting, in (0, 1]
  float min_progress_radps = 0.3F;   ///< an error shrinking at least this fast is the robot correcting itself
  float u_turn_above_rad = 2.5F;     ///< beyond this error (about 145 degrees) turning either way is progress
  /// A robot the teacher watches closely (standing still, or about to run into a block) is corrected beyond this
  /// error (about 11 degrees) rather than the threshold.
  float close_watch_correct_above_rad = 0.2F;
  /// None (the default): scripted, correct_above_rad and reaction_time_s every time, bit for bit as before it
  /// existed. Set: those two are drawn per correction instead, and the deflection trembles.
  std::optional<TeacherVariability> variability;
};

class HeadingTeacher {
 public:
  explicit HeadingTeacher(const HeadingTeacherParameters& parameters = {});

  /// The joystick turn axis for this step: 0 when not correcting. With `may_start` false no correction starts, but
  /// one under way goes on until the robot is aligned with `desired_rad`. `close_watch`: the robot has not moved
  /// for a while (StandingStill) or is about to run into a block (Guidance::into_block), and a correction starts
  /// beyond close_watch_correct_above_rad. A correction started with `overshoot_rad` goes on until the robot is
  /// that far past `desired_rad`, on the side it turns to.
  float turn_axis(float heading_rad, float desired_rad, double time_s, bool may_start = true,
                  bool close_watch = false, float overshoot_rad = 0.0F);

  std::uint32_t corrections() const { return corrections_; }
  bool correcting() const { return correcting_; }
  /// The threshold and reaction time of the correction under way, or else of the next one. Varied, they are drawn
  /// at the start and whenever a correction ends.
  float correct_above_rad() const { return correct_above_rad_; }
  float reaction_time_s() const { return reaction_time_s_; }

 private:
  void draw_next_correction();
  float deflected_axis(float error_rad);

  HeadingTeacherParameters parameters_;
  float correct_above_rad_;
  float reaction_time_s_;
  /// Two streams, so that the thresholds and reaction times a seed gives do not depend on how long corrections
  /// lasted (the tremor draws once a corrected step): the n-th correction's draws are the same whatever the robot did.
  SplitMix64 correction_draws_;
  SplitMix64 tremor_;
  bool correcting_ = false;
  float overshoot_rad_ = 0.0F;
  bool wrong_ = false;
  double wrong_since_s_ = 0.0;
  bool has_previous_ = false;
  float previous_error_rad_ = 0.0F;
  float previous_heading_rad_ = 0.0F;
  double previous_time_s_ = 0.0;
  std::uint32_t corrections_ = 0;
};

}  // namespace leash::sim
