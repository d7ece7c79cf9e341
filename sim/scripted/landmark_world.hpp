#pragma once
// A synthetic 2-D world for scripted-signal scenarios (no physics, no images): a rectangular room whose walls
// carry landmarks at known positions, each with a fixed random signature. Rendering a panorama gives, for the
// nearest landmarks, their signature and their azimuth seen from the robot's position: exactly what the vision
// would deliver, without the vision, so the model can be tested on its own.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "firmware/common/capacity.hpp"
#include "firmware/model/place_cells.hpp"
#include "sim/geometry/pose.hpp"

namespace leash::sim {

struct LandmarkWorldParameters {
  float room_width_m = 6.0F;    ///< x from 0 to width
  float room_depth_m = 6.0F;    ///< y from 0 to depth
  int landmarks_per_wall = 10;  ///< evenly spaced along each wall
  std::uint64_t seed = 1;       ///< signatures are drawn from this
  /// Azimuth noise of each rendered landmark, standard deviation (compass and pixel noise).
  float azimuth_noise_rad = 0.01F;
  /// A panorama holds at most this many landmarks, the nearest: what a camera picks out of a room.
  std::size_t visible_landmarks = 32;
};

struct WorldLandmark {
  float x_m = 0.0F;
  float y_m = 0.0F;
  LocalView signature;
};

class LandmarkWorld {
 public:
  explicit LandmarkWorld(const LandmarkWorldParameters& parameters = {});

  /// The nearest landmarks (nearest = most salient; at most visible_landmarks and kMax), signature and azimuth
  /// from `pose`. `noise_seed` makes the azimuth noise reproducible per call.
  template <std::size_t kMax>
  void render(const Pose2D& pose, std::uint64_t noise_seed, BoundedVector<Landmark, kMax>& panorama) const {
    panorama.clear();
    order_by_distance(pose);
    const std::size_t visible = order_.size() < parameters_.visible_landmarks ? order_.size() : parameters_.visible_landmarks;
    for (std::size_t n = 0; n < visible && !panorama.full(); ++n) panorama.push_back(rendered(pose, order_[n], noise_seed));
  }

  /// Distance from the pose to the room's wall straight ahead: what the ultrasonic sensor would measure.
  float range_ahead_m(const Pose2D& pose) const;

  const std::vector<WorldLandmark>& landmarks() const { return landmarks_; }
  const LandmarkWorldParameters& parameters() const { return parameters_; }

 private:
  void order_by_distance(const Pose2D& pose) const;
  Landmark rendered(const Pose2D& pose, std::size_t index, std::uint64_t noise_seed) const;

  LandmarkWorldParameters parameters_;
  std::vector<WorldLandmark> landmarks_;
  mutable std::vector<std::size_t> order_;
};

}  // namespace leash::sim
