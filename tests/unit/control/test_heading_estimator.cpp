// The heading estimator: the compass alone at tau = 0, odometry between reads, the compass's noise cut by about
// sqrt(dt / (2 tau)), a lag of e * omega * tau for an odometry that turns e too far, the wrap at 2 pi, and a restart
// from the compass after a gap.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "firmware/common/angles.hpp"
#include "firmware/control/heading_estimator.hpp"

using namespace leash;

namespace {

constexpr double kPeriod_s = 0.05;  // the controller's 20 Hz
const DriveGeometry kDrive;         // r = 0.035 m, b = 0.2 m

/// Encoder speeds that turn the robot at `yaw_rate_radps` by the nominal geometry (times `odometry_scale`).
WheelState turning_at(float yaw_rate_radps, float odometry_scale = 1.0F) {
  const float wheel_radps = odometry_scale * yaw_rate_radps * kDrive.track_width_m / (2.0F * kDrive.wheel_radius_m);
  WheelState wheels;
  wheels.velocity_radps[static_cast<int>(WheelSide::left)] = 5.0F - wheel_radps;
  wheels.velocity_radps[static_cast<int>(WheelSide::right)] = 5.0F + wheel_radps;
  return wheels;
}

/// Signed error of `estimate_rad` against `truth_rad`.
float error_rad(float estimate_rad, double truth_rad) {
  return wrap_to_pi(estimate_rad - static_cast<float>(truth_rad));
}

}  // namespace

TEST_CASE("Heading estimator: with no time constant it is the compass's read") {
  HeadingEstimator estimator({.compass_time_constant_s = 0.0F});
  CHECK(estimator.update(0.0, 1.25F, turning_at(0.5F), kDrive) == 1.25F);
  CHECK(estimator.update(kPeriod_s, 3.5F, turning_at(0.5F), kDrive) == 3.5F);
  CHECK(estimator.update(2 * kPeriod_s, -0.5F, turning_at(0.5F), kDrive) == Approx(kTwoPi - 0.5F));
}

TEST_CASE("Heading estimator: between compass reads it turns by the odometry") {
  // A compass that never changes, and a long time constant: the estimate follows the wheels.
  HeadingEstimator estimator({.compass_time_constant_s = 1000.0F});
  CHECK(estimator.update(0.0, 1.0F, turning_at(0.4F), kDrive) == 1.0F);
  float heading_rad = 1.0F;
  for (int step = 1; step <= 20; ++step) heading_rad = estimator.update(step * kPeriod_s, 1.0F, turning_at(0.4F), kDrive);
  // 1 s at 0.4 rad/s; the compass pulls back 1/20000 of a difference of at most 0.4 rad per step.
  CHECK(heading_rad == Approx(1.4F).margin(0.005F));
}

TEST_CASE("Heading estimator: white compass noise shrinks by about sqrt(dt / (2 tau))") {
  const float sigma_rad = 0.05F;
  const float tau_s = 1.0F;
  HeadingEstimator estimator({.compass_time_constant_s = tau_s});
  std::mt19937 bits(7);
  std::normal_distribution<float> noise(0.0F, sigma_rad);
  const float yaw_rate_radps = 0.3F;
  double sum_squares = 0.0;
  int counted = 0;
  for (int step = 0; step < 20000; ++step) {
    const double t_s = step * kPeriod_s;
    const double truth_rad = 2.0 + yaw_rate_radps * t_s;
    const float estimate_rad = estimator.update(t_s, wrap_to_two_pi(static_cast<float>(truth_rad) + noise(bits)),
                                                turning_at(yaw_rate_radps), kDrive);
    if (step < 200) continue;  // ten time constants to forget the first read
    const float error = error_rad(estimate_rad, truth_rad);
    sum_squares += static_cast<double>(error) * error;
    ++counted;
  }
  const double expected_rad = sigma_rad * std::sqrt(kPeriod_s / (2.0 * tau_s));  // 0.0079 rad
  CHECK(std::sqrt(sum_squares / counted) == Approx(expected_rad).epsilon(0.15));
}

TEST_CASE("Heading estimator: an odometry that turns too far lags by e * omega * tau") {
  const float tau_s = 0.5F;
  const float yaw_rate_radps = 0.6F;
  const float scale_error = 0.05F;
  HeadingEstimator estimator({.compass_time_constant_s = tau_s});
  float error = 0.0F;
  for (int step = 0; step < 200; ++step) {
    const double t_s = step * kPeriod_s;
    const double truth_rad = yaw_rate_radps * t_s;
    error = error_rad(estimator.update(t_s, wrap_to_two_pi(static_cast<float>(truth_rad)),
                                       turning_at(yaw_rate_radps, 1.0F + scale_error), kDrive),
                      truth_rad);
  }
  // The discrete filter's steady state: e * omega * dt * (1 - g) / g with g = dt / tau, close to e * omega * tau.
  const double gain = kPeriod_s / tau_s;
  CHECK(error == Approx(scale_error * yaw_rate_radps * kPeriod_s * (1.0 - gain) / gain).epsilon(0.02));
  CHECK(error > 0.0F);
}

TEST_CASE("Heading estimator: crossing north stays continuous") {
  HeadingEstimator estimator({.compass_time_constant_s = 1.0F});
  float previous_rad = estimator.update(0.0, kTwoPi - 0.1F, turning_at(1.0F), kDrive);
  for (int step = 1; step <= 10; ++step) {
    const double t_s = step * kPeriod_s;
    const float estimate_rad = estimator.update(t_s, wrap_to_two_pi(kTwoPi - 0.1F + static_cast<float>(t_s)),
                                                turning_at(1.0F), kDrive);
    CHECK(estimate_rad >= 0.0F);
    CHECK(estimate_rad < kTwoPi);
    CHECK(circular_distance(estimate_rad, previous_rad) == Approx(kPeriod_s).margin(1e-4));
    previous_rad = estimate_rad;
  }
  CHECK(previous_rad == Approx(0.4F).margin(1e-4));
}

TEST_CASE("Heading estimator: after a gap or a step back in time it restarts from the compass") {
  HeadingEstimator estimator({.compass_time_constant_s = 1.0F});
  estimator.update(0.0, 1.0F, turning_at(0.0F), kDrive);
  CHECK(estimator.update(kPeriod_s, 1.5F, turning_at(0.0F), kDrive) == Approx(1.0F + 0.5F * 0.05F));
  CHECK(estimator.update(1.0, 2.0F, turning_at(0.0F), kDrive) == 2.0F);  // 0.95 s without an update
  CHECK(estimator.update(0.5, 2.5F, turning_at(0.0F), kDrive) == 2.5F);  // the clock went back
}
