#pragma once
// A teacher on the leash, as a program: it knows the right heading (from the task and the true pose). When the robot
// heads wrong by more than a threshold for longer than a reaction time, it deflects the joystick toward the right
// heading and holds it until the robot is aligned again. Each deflection is one correction. Like a patient human
// teacher, it does not count the time the robot spends already turning toward the right heading, and a robot
// making a U-turn on its own is not heading wrong whichever way it turns.

#include <cstdint>

namespace leash::sim {

struct HeadingTeacherParameters {
  /// Start correcting beyond this heading error (about 34 degrees)...
  float correct_above_rad = 0.6F;
  /// ...once it has lasted this long. A stricter teacher (0.45 rad, 0.5 s) corrected the robot at route corners
  /// half a second before the next couple would have turned it: corrections in which nothing is wrong enough to
  /// learn (Eq. 3 never fires), back every round (docs/sil.md).
  float reaction_time_s = 1.0F;
  float release_below_rad = 0.08F;   ///< release the joystick once aligned within this
  float deflection = 0.8F;           ///< joystick turn axis while correcting, in (0, 1]
  float min_progress_radps = 0.3F;   ///< an error shrinking at least this fast is the robot correcting itself
  float u_turn_above_rad = 2.5F;     ///< beyond this error (about 145 degrees) turning either way is progress
};

class HeadingTeacher {
 public:
  explicit HeadingTeacher(const HeadingTeacherParameters& parameters = {}) : parameters_(parameters) {}

  /// The joystick turn axis for this step: 0 when not correcting.
  float turn_axis(float heading_rad, float desired_rad, double time_s);

  std::uint32_t corrections() const { return corrections_; }
  bool correcting() const { return correcting_; }

 private:
  HeadingTeacherParameters parameters_;
  bool correcting_ = false;
  bool wrong_ = false;
  double wrong_since_s_ = 0.0;
  bool has_previous_ = false;
  float previous_error_rad_ = 0.0F;
  float previous_heading_rad_ = 0.0F;
  double previous_time_s_ = 0.0;
  std::uint32_t corrections_ = 0;
};

}  // namespace leash::sim
