#pragma once
// How a teacher who knows a route says which way to go: the heading toward a point a little further along the
// route than the robot's nearest point on it (pure pursuit). A robot beside the route is led back onto it at a
// slant instead of being sent to a via point it has already passed, and progress along the route only moves
// forward, so a later stretch of the route that passes close by is not taken for the current one.

#include <vector>

#include "sim/geometry/floor_point.hpp"
#include "sim/geometry/pose.hpp"

namespace leash::sim {

struct RouteFollowerParameters {
  /// Head for the point this far along the route beyond the robot's nearest point on it. 1.2 m, about twice the
  /// half-maximum radius of a place field (0.68 m): with 0.6 m the wanted heading swung through a via point's
  /// whole turn within half a metre, a sharper turn than one place cell's couple can follow, and the robot was
  /// corrected there round after round, half a second before the next place cell would have turned it
  /// (docs/experiment-log.md, the sixth round, has the trace and the look-aheads measured).
  float look_ahead_m = 1.2F;
  /// The nearest point is searched only this far beyond the progress so far: enough for any step of a robot at
  /// 0.2 m/s, short enough not to reach a later stretch of a route that doubles back.
  float search_window_m = 1.0F;
};

class RouteFollower {
 public:
  explicit RouteFollower(const RouteFollowerParameters& parameters = {}) : parameters_(parameters) {}

  /// A new route: from `start` through `via`, in order, to `goal`.
  void start(FloorPoint start, const std::vector<FloorPoint>& via, FloorPoint goal);

  /// The heading to hold at `pose` (compass frame, [0, 2 pi)); advances the progress along the route.
  float desired_heading_rad(const Pose2D& pose);

  /// Distance along the route to the robot's nearest point on it, from the start.
  float progress_m() const { return progress_m_; }
  float length_m() const { return arc_m_.empty() ? 0.0F : arc_m_.back(); }

 private:
  FloorPoint point_at(float arc_m) const;

  RouteFollowerParameters parameters_;
  std::vector<FloorPoint> points_;
  std::vector<float> arc_m_;  ///< distance along the route to each point
  float progress_m_ = 0.0F;
};

}  // namespace leash::sim
