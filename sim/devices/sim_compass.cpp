#include "sim/devices/sim_compass.hpp"

#include "firmware/common/angles.hpp"

namespace leash::sim {

SimCompass::SimCompass(const RobotBody& body, const hal::Clock& clock, std::uint64_t seed,
                       const SimCompassParameters& parameters)
    : body_(body), clock_(clock), parameters_(parameters), noise_(seed) {}

Sample<float> SimCompass::read() noexcept {
  const Pose2D pose = body_.pose();
  float heading_rad = pose.heading_rad + parameters_.noise_sigma_rad * static_cast<float>(noise_.next());
  if (const auto& anomaly = parameters_.anomaly) {
    const float dx_m = pose.x_m - anomaly->centre_x_m;
    const float dy_m = pose.y_m - anomaly->centre_y_m;
    if (dx_m * dx_m + dy_m * dy_m <= anomaly->radius_m * anomaly->radius_m) heading_rad += anomaly->bias_rad;
  }
  return {wrap_to_two_pi(heading_rad), clock_.now_s(), SampleStatus::ok};
}

}  // namespace leash::sim
