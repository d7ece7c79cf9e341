#pragma once
// The robot's heading, estimated from two sensors that err in opposite ways: the compass is right on average but
// noisy from one read to the next; the wheels' odometry is smooth but drifts (a wheel's radius, the track's
// effective width and slip are never exactly the nominal ones). A complementary filter turns by the odometry's yaw
// between two steps, then moves toward the compass by dt / tau of the difference:
//
//   theta(t) = theta(t - dt) + dtheta_odo + min(1, dt / tau) * wrap(theta_compass(t) - theta(t - dt) - dtheta_odo)
//
// With the compass's noise white and of deviation sigma, the estimate's is about sigma * sqrt(dt / (2 tau)); a
// relative yaw error e of the odometry while turning at omega costs a lag of about e * omega * tau. tau = 0 is the
// compass alone, as the paper's robot had it (the model switch heading_estimate). docs/design.md, "The heading".
//
// The controller calls update() only on steps the safety monitor passed, so both samples are fresh and finite.

#include <cmath>

#include "firmware/common/angles.hpp"
#include "firmware/control/drive_kinematics.hpp"
#include "firmware/io/device_values.hpp"

namespace leash {

struct HeadingEstimatorParameters {
  /// How long the compass takes to pull the estimate back (s); 0: the compass's read as it is (the paper). 1 s
  /// leaves a sixth of the compass's noise and, with a wheel 2 % off, lags a turn by about a degree.
  float compass_time_constant_s = 1.0F;
  /// A gap between two updates longer than this (a safety stop, a late step) restarts from the compass, since the
  /// odometry of the gap is unknown.
  float max_gap_s = 0.25F;
};

class HeadingEstimator {
 public:
  explicit HeadingEstimator(const HeadingEstimatorParameters& parameters = {}) : parameters_(parameters) {}

  /// The heading in [0, 2 pi) at `time_s`, from the compass's read and the wheels' encoder speeds.
  float update(double time_s, float compass_heading_rad, const WheelState& wheels, const DriveGeometry& drive) {
    const float yaw_rate_radps = drive.wheel_radius_m / drive.track_width_m *
                                 (wheels.velocity_radps[static_cast<int>(WheelSide::right)] -
                                  wheels.velocity_radps[static_cast<int>(WheelSide::left)]);
    const double dt_s = time_s - last_time_s_;
    if (parameters_.compass_time_constant_s <= 0.0F || !started_ || dt_s < 0.0 || dt_s > parameters_.max_gap_s) {
      heading_rad_ = wrap_to_two_pi(compass_heading_rad);
    } else {
      // The trapezoid of the two steps' yaw rates: the motors' lag makes the speed change within a step.
      const float predicted_rad = heading_rad_ + 0.5F * (yaw_rate_radps + last_yaw_rate_radps_) * static_cast<float>(dt_s);
      const float gain = std::fmin(1.0F, static_cast<float>(dt_s) / parameters_.compass_time_constant_s);
      heading_rad_ = wrap_to_two_pi(predicted_rad + gain * wrap_to_pi(compass_heading_rad - predicted_rad));
    }
    started_ = true;
    last_time_s_ = time_s;
    last_yaw_rate_radps_ = yaw_rate_radps;
    return heading_rad_;
  }

 private:
  HeadingEstimatorParameters parameters_;
  bool started_ = false;
  double last_time_s_ = 0.0;
  float last_yaw_rate_radps_ = 0.0F;
  float heading_rad_ = 0.0F;
};

}  // namespace leash
