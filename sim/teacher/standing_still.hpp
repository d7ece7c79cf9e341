#pragma once
// Whether the robot has stood still for a while, as a teacher watching it sees: it has not moved a few centimetres
// from where it stood for some seconds. A robot that waits in front of a block with its heading aligned on the
// couple that brought it there, and the block within its stop range, never moves again on its own.

#include <cmath>

#include "sim/geometry/pose.hpp"

namespace leash::sim {

struct StandingStillParameters {
  float moved_m = 0.03F;   ///< farther than this from where it stood, the robot has moved
  float after_s = 3.0F;    ///< still for this long: standing still
};

class StandingStill {
 public:
  explicit StandingStill(const StandingStillParameters& parameters = {}) : parameters_(parameters) {}

  /// Watches the robot at `pose`; true once it has stayed within moved_m for after_s.
  bool update(const Pose2D& pose, double time_s) {
    if (!watching_ || std::hypot(pose.x_m - anchor_.x_m, pose.y_m - anchor_.y_m) > parameters_.moved_m) {
      watching_ = true;
      anchor_ = pose;
      since_s_ = time_s;
    }
    return time_s - since_s_ >= parameters_.after_s;
  }

 private:
  StandingStillParameters parameters_;
  bool watching_ = false;
  Pose2D anchor_;
  double since_s_ = 0.0;
};

}  // namespace leash::sim
