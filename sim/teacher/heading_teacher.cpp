#include "sim/teacher/heading_teacher.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/common/angles.hpp"

namespace leash::sim {

namespace {

// XORed into the run's seed: the teacher's own streams. Any constants would do; these are fixed so that a seed
// gives the same teacher in every build.
constexpr std::uint64_t kCorrectionStream = 0x7EAC4E7C0771ECD5ULL;
constexpr std::uint64_t kTremorStream = 0x7EAC4E77E3B1E5EDULL;
// A uniform tremor within +-h has standard deviation h / sqrt(3).
constexpr double kHalfWidthPerStddev = 1.7320508075688772;

std::uint64_t variability_seed(const HeadingTeacherParameters& parameters) {
  return parameters.variability ? parameters.variability->seed : 0U;
}

float draw(SplitMix64& bits, const DrawRange& range) {
  return static_cast<float>(bits.uniform(range.min, range.max));
}

}  // namespace

HeadingTeacher::HeadingTeacher(const HeadingTeacherParameters& parameters)
    : parameters_(parameters),
      correct_above_rad_(parameters.correct_above_rad),
      reaction_time_s_(parameters.reaction_time_s),
      correction_draws_(variability_seed(parameters) ^ kCorrectionStream),
      tremor_(variability_seed(parameters) ^ kTremorStream) {
  draw_next_correction();
}

void HeadingTeacher::draw_next_correction() {
  if (!parameters_.variability) return;
  correct_above_rad_ = draw(correction_draws_, parameters_.variability->correct_above_rad);
  reaction_time_s_ = draw(correction_draws_, parameters_.variability->reaction_time_s);
}

float HeadingTeacher::deflected_axis(float error_rad) {
  const float axis = error_rad > 0.0F ? parameters_.deflection : -parameters_.deflection;
  if (!parameters_.variability) return axis;
  const double half_width = kHalfWidthPerStddev * parameters_.variability->joystick_noise;
  return std::clamp(axis + static_cast<float>(tremor_.uniform(-half_width, half_width)), -1.0F, 1.0F);
}

float HeadingTeacher::turn_axis(float heading_rad, float desired_rad, double time_s, bool may_start,
                                bool close_watch, float overshoot_rad) {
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
    const float aim_error_rad = wrap_to_pi(desired_rad + overshoot_rad_ - heading_rad);
    if (std::fabs(aim_error_rad) < parameters_.release_below_rad) {
      correcting_ = false;
      wrong_ = false;
      overshoot_rad_ = 0.0F;
      draw_next_correction();
      return 0.0F;
    }
    return deflected_axis(aim_error_rad);
  } else {
    const float threshold_rad =
        close_watch ? std::min(correct_above_rad_, parameters_.close_watch_correct_above_rad) : correct_above_rad_;
    if (!may_start || magnitude_rad <= threshold_rad || improving) {
      wrong_ = false;
      return 0.0F;
    }
    if (!wrong_) {
      wrong_ = true;
      wrong_since_s_ = time_s;
    }
    if (time_s - wrong_since_s_ < reaction_time_s_) return 0.0F;
    correcting_ = true;
    overshoot_rad_ = error_rad > 0.0F ? overshoot_rad : -overshoot_rad;
    ++corrections_;
  }
  return deflected_axis(error_rad);
}

}  // namespace leash::sim
