#include "sim/teacher/heading_teacher.hpp"

#include "firmware/common/angles.hpp"

namespace leash::sim {

float HeadingTeacher::turn_axis(float heading_rad, float desired_rad, double time_s) {
  const float error_rad = wrap_to_pi(desired_rad - heading_rad);
  const float magnitude_rad = error_rad < 0.0F ? -error_rad : error_rad;
  const float dt_s = static_cast<float>(time_s - previous_time_s_);
  const float min_change_rad = parameters_.min_progress_radps * dt_s;
  const bool shrinking = previous_error_rad_ - magnitude_rad >= min_change_rad;
  const float turned_rad = wrap_to_pi(heading_rad - previous_heading_rad_);
  const bool turning_around =
      magnitude_rad > parameters_.u_turn_above_rad && (turned_rad >= min_change_rad || -turned_rad >= min_change_rad);
  const bool improving = has_previous_ && dt_s > 0.0F && (shrinking || turning_around);
  has_previous_ = true;
  previous_error_rad_ = magnitude_rad;
  previous_heading_rad_ = heading_rad;
  previous_time_s_ = time_s;
  if (correcting_) {
    if (magnitude_rad < parameters_.release_below_rad) {
      correcting_ = false;
      wrong_ = false;
      return 0.0F;
    }
  } else {
    if (magnitude_rad <= parameters_.correct_above_rad || improving) {
      wrong_ = false;
      return 0.0F;
    }
    if (!wrong_) {
      wrong_ = true;
      wrong_since_s_ = time_s;
    }
    if (time_s - wrong_since_s_ < parameters_.reaction_time_s) return 0.0F;
    correcting_ = true;
    ++corrections_;
  }
  return error_rad > 0.0F ? parameters_.deflection : -parameters_.deflection;
}

}  // namespace leash::sim
