#include "sim/devices/sim_ultrasonic.hpp"

#include <algorithm>
#include <cmath>

namespace leash::sim {

SimUltrasonic::SimUltrasonic(const BulletScene& scene, const RobotBody& body, const hal::Clock& clock,
                             const SimUltrasonicParameters& parameters)
    : scene_(scene), body_(body), clock_(clock), parameters_(parameters) {}

float SimUltrasonic::nearest_echo_m() const {
  const Pose2D pose = body_.pose();
  const float radius_m = body_.parameters().body_radius_m;
  const btVector3 sensor(pose.x_m + radius_m * std::cos(pose.heading_rad),
                         pose.y_m + radius_m * std::sin(pose.heading_rad), parameters_.height_m);
  // Each ray starts a body radius behind the sensor, inside the robot (which rays skip), so that an obstacle
  // pressed against the front, even a few millimetres into the body, still echoes instead of vanishing.
  const float back_off_m = radius_m;
  const int count = std::max(parameters_.ray_count, 1);
  const float first_rad = count > 1 ? -parameters_.half_angle_rad : 0.0F;
  const float step_rad = count > 1 ? 2.0F * parameters_.half_angle_rad / static_cast<float>(count - 1) : 0.0F;
  float nearest_m = parameters_.max_range_m + 1.0F;
  for (int i = 0; i < count; ++i) {
    const float angle_rad = pose.heading_rad + first_rad + step_rad * static_cast<float>(i);
    const btVector3 direction(std::cos(angle_rad), std::sin(angle_rad), 0);
    RayHit hit;
    if (scene_.cast_closest(sensor - direction * back_off_m, sensor + direction * parameters_.max_range_m, hit)) {
      nearest_m = std::min(nearest_m, hit.distance_m - back_off_m);
    }
  }
  return nearest_m;
}

Sample<float> SimUltrasonic::read() noexcept {
  const float range_m = nearest_echo_m();
  if (range_m < parameters_.min_range_m) {
    last_.status = SampleStatus::out_of_range;
    return last_;
  }
  last_ = {std::min(range_m, parameters_.max_range_m), clock_.now_s(), SampleStatus::ok};
  return last_;
}

}  // namespace leash::sim
