#include "sim/teacher/guidance.hpp"

#include <cmath>

#include "firmware/common/angles.hpp"

namespace leash::sim {

float nearest_right_heading_rad(float heading_rad, const Guidance& guidance) {
  if (!guidance.goal_heading_rad) return guidance.desired_heading_rad;
  const float route_error_rad = std::fabs(wrap_to_pi(guidance.desired_heading_rad - heading_rad));
  const float goal_error_rad = std::fabs(wrap_to_pi(*guidance.goal_heading_rad - heading_rad));
  return goal_error_rad < route_error_rad ? *guidance.goal_heading_rad : guidance.desired_heading_rad;
}

}  // namespace leash::sim
