// The compass: the true heading plus seeded Gaussian noise of 1 degree, plus a bias inside a magnetic anomaly only.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "firmware/common/angles.hpp"
#include "tests/sil/physics/sim_rig.hpp"
#include "tests/sil/physics/test_worlds.hpp"

using namespace leash;
using namespace leash::sim;
using namespace leash::sim::test;

namespace {

constexpr float kDegree_rad = 0.017453292F;
constexpr int kSamples = 10000;

struct ErrorStatistics {
  double mean_rad = 0.0;
  double deviation_rad = 0.0;
};

/// Reading minus true heading, over kSamples reads of a robot standing still.
ErrorStatistics compass_error(SimRig& rig) {
  const float truth_rad = rig.robot().pose().heading_rad;
  std::vector<double> errors;
  for (int i = 0; i < kSamples; ++i) {
    const Sample<float> reading = rig.compass.read();
    REQUIRE(reading.status == SampleStatus::ok);
    REQUIRE(reading.value >= 0.0F);
    REQUIRE(reading.value < kTwoPi);
    errors.push_back(wrap_to_pi(reading.value - truth_rad));
  }
  ErrorStatistics statistics;
  for (double error : errors) statistics.mean_rad += error / kSamples;
  for (double error : errors) statistics.deviation_rad += (error - statistics.mean_rad) * (error - statistics.mean_rad);
  statistics.deviation_rad = std::sqrt(statistics.deviation_rad / (kSamples - 1));
  return statistics;
}

SimCompassParameters with_anomaly(float centre_x_m, float centre_y_m, float radius_m, float bias_rad) {
  SimCompassParameters parameters;
  parameters.anomaly = MagneticAnomaly{centre_x_m, centre_y_m, radius_m, bias_rad};
  return parameters;
}

}  // namespace

TEST_CASE("Compass: noise of mean 0 and standard deviation 1 degree, wrapped to 0 to 2 pi near north too") {
  // Heading 0.003 rad: a third of the readings fall below north and must wrap to just under 2 pi.
  const float heading_rad = GENERATE(1.0F, 0.003F);
  SimRig rig(room(6.0F, 6.0F, {3.0F, 3.0F, heading_rad}), 7);
  const ErrorStatistics error = compass_error(rig);
  // Standard errors over 10,000 samples: 0.01 degree on the mean, 0.7 % on the deviation.
  CHECK(std::abs(error.mean_rad) < 0.04 * kDegree_rad);
  CHECK(error.deviation_rad == Approx(kDegree_rad).epsilon(0.03));
}

TEST_CASE("Compass: stamped with sim time") {
  SimRig rig(room(6.0F, 6.0F, {3.0F, 3.0F, 1.0F}));
  rig.run_for(1.5F);
  CHECK(rig.compass.read().stamp_s == rig.clock.now_s());
}

TEST_CASE("Compass: an anomaly adds its bias inside its disk only") {
  constexpr float kBias_rad = 0.3F;
  struct Case {
    float centre_x_m;
    float expected_bias_rad;
  };
  // The robot stands at (3, 3); the disk of radius 0.5 m is centred on the x axis through it.
  const Case c = GENERATE(Case{3.0F, kBias_rad}, Case{3.49F, kBias_rad}, Case{3.51F, 0.0F}, Case{5.0F, 0.0F});
  SimRig rig(room(6.0F, 6.0F, {3.0F, 3.0F, 1.0F}), 7, with_anomaly(c.centre_x_m, 3.0F, 0.5F, kBias_rad));
  const ErrorStatistics error = compass_error(rig);
  CHECK(error.mean_rad == Approx(c.expected_bias_rad).margin(0.04 * kDegree_rad));
  CHECK(error.deviation_rad == Approx(kDegree_rad).epsilon(0.03));
}

TEST_CASE("Compass: the anomaly acts where the robot drives, not where it started") {
  // Driving east from x = 1 through a disk at x = 3: the bias appears on entering and leaves on exit.
  SimRig rig(room(6.0F, 6.0F, {1.0F, 3.0F, 0.0F}), 7, with_anomaly(3.0F, 3.0F, 0.5F, 0.5F));
  rig.wheels.command(10.0F, 10.0F);
  int steps_inside = 0;
  int biased_inside = 0;
  int biased_outside = 0;
  rig.run_for(10.0F, [&] {
    const Pose2D pose = rig.robot().pose();
    const bool biased = wrap_to_pi(rig.compass.read().value - pose.heading_rad) > 0.25F;  // ~14 sigma apart
    const bool inside = std::abs(pose.x_m - 3.0F) <= 0.5F;
    steps_inside += inside ? 1 : 0;
    (inside ? biased_inside : biased_outside) += biased ? 1 : 0;
  });
  CHECK(steps_inside > 0);
  CHECK(biased_inside == steps_inside);
  CHECK(biased_outside == 0);
}
