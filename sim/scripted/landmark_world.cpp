#include "sim/scripted/landmark_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "firmware/common/angles.hpp"
#include "sim/world/gaussian_noise.hpp"
#include "sim/world/splitmix64.hpp"

namespace leash::sim {

LandmarkWorld::LandmarkWorld(const LandmarkWorldParameters& parameters) : parameters_(parameters) {
  SplitMix64 random(parameters.seed);
  const float w = parameters.room_width_m;
  const float d = parameters.room_depth_m;
  const int n = parameters.landmarks_per_wall;
  for (int wall = 0; wall < 4; ++wall) {
    for (int i = 0; i < n; ++i) {
      const float along = (static_cast<float>(i) + 0.5F) / static_cast<float>(n);
      WorldLandmark landmark;
      switch (wall) {
        case 0: landmark.x_m = along * w; landmark.y_m = 0.0F; break;
        case 1: landmark.x_m = w; landmark.y_m = along * d; break;
        case 2: landmark.x_m = (1.0F - along) * w; landmark.y_m = d; break;
        default: landmark.x_m = 0.0F; landmark.y_m = (1.0F - along) * d; break;
      }
      for (float& value : landmark.signature.values) value = static_cast<float>(random.uniform(0.0, 1.0));
      landmarks_.push_back(landmark);
    }
  }
  order_.resize(landmarks_.size());
}

void LandmarkWorld::order_by_distance(const Pose2D& pose) const {
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  auto distance_squared = [&](std::size_t i) {
    const float dx = landmarks_[i].x_m - pose.x_m;
    const float dy = landmarks_[i].y_m - pose.y_m;
    return dx * dx + dy * dy;
  };
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::size_t a, std::size_t b) { return distance_squared(a) < distance_squared(b); });
}

Landmark LandmarkWorld::rendered(const Pose2D& pose, std::size_t index, std::uint64_t noise_seed) const {
  const WorldLandmark& source = landmarks_[index];
  // The world's seed, the call's and the landmark's index each change the noise: each is spread over all 64 bits
  // (odd multipliers of SplitMix64's own kind) before they are mixed into one stream's seed.
  SplitMix64 mixer(parameters_.seed ^ (noise_seed * 0x9E3779B97F4A7C15ULL) ^
                   (static_cast<std::uint64_t>(index) * 0xC2B2AE3D27D4EB4FULL));
  GaussianNoise noise(mixer.next());
  const float dx = source.x_m - pose.x_m;
  const float dy = source.y_m - pose.y_m;
  Landmark landmark;
  landmark.view = source.signature;
  landmark.azimuth_rad = wrap_to_two_pi(std::atan2(dy, dx) + parameters_.azimuth_noise_rad * static_cast<float>(noise.next()));
  landmark.saliency = 1.0F / std::max(std::sqrt(dx * dx + dy * dy), 0.01F);
  return landmark;
}

float LandmarkWorld::range_ahead_m(const Pose2D& pose) const {
  const float cos_h = std::cos(pose.heading_rad);
  const float sin_h = std::sin(pose.heading_rad);
  float range_m = std::numeric_limits<float>::infinity();
  if (cos_h > 1e-6F) range_m = std::min(range_m, (parameters_.room_width_m - pose.x_m) / cos_h);
  if (cos_h < -1e-6F) range_m = std::min(range_m, -pose.x_m / cos_h);
  if (sin_h > 1e-6F) range_m = std::min(range_m, (parameters_.room_depth_m - pose.y_m) / sin_h);
  if (sin_h < -1e-6F) range_m = std::min(range_m, -pose.y_m / sin_h);
  return std::max(range_m, 0.0F);
}

}  // namespace leash::sim
