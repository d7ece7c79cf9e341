#include "sim/teacher/route_follower.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/common/angles.hpp"

namespace leash::sim {

void RouteFollower::start(FloorPoint start, const std::vector<FloorPoint>& via, FloorPoint goal) {
  points_.clear();
  arc_m_.clear();
  points_.push_back(start);
  points_.insert(points_.end(), via.begin(), via.end());
  points_.push_back(goal);
  arc_m_.push_back(0.0F);
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const float length_m = std::hypot(points_[i].x_m - points_[i - 1].x_m, points_[i].y_m - points_[i - 1].y_m);
    arc_m_.push_back(arc_m_.back() + length_m);
  }
  progress_m_ = 0.0F;
}

FloorPoint RouteFollower::point_at(float arc_m) const {
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const float segment_m = arc_m_[i] - arc_m_[i - 1];
    if (arc_m <= arc_m_[i] && segment_m > 0.0F) {
      const float t = std::clamp((arc_m - arc_m_[i - 1]) / segment_m, 0.0F, 1.0F);
      return {points_[i - 1].x_m + t * (points_[i].x_m - points_[i - 1].x_m),
              points_[i - 1].y_m + t * (points_[i].y_m - points_[i - 1].y_m)};
    }
  }
  return points_.back();
}

float RouteFollower::desired_heading_rad(const Pose2D& pose) {
  if (points_.empty()) return pose.heading_rad;
  const float window_end_m = std::min(progress_m_ + parameters_.search_window_m, length_m());
  float nearest_arc_m = progress_m_;
  float nearest_distance_m = INFINITY;
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const float low_m = std::max(arc_m_[i - 1], progress_m_);
    const float high_m = std::min(arc_m_[i], window_end_m);
    const float segment_m = arc_m_[i] - arc_m_[i - 1];
    if (low_m > high_m || segment_m <= 0.0F) continue;
    // Project the robot on the segment, then keep the projection within the searched part of it.
    const FloorPoint& a = points_[i - 1];
    const FloorPoint& b = points_[i];
    const float along_m = ((pose.x_m - a.x_m) * (b.x_m - a.x_m) + (pose.y_m - a.y_m) * (b.y_m - a.y_m)) / segment_m;
    const float arc_m = std::clamp(arc_m_[i - 1] + along_m, low_m, high_m);
    const FloorPoint on_route = point_at(arc_m);
    const float distance_m = std::hypot(pose.x_m - on_route.x_m, pose.y_m - on_route.y_m);
    if (distance_m < nearest_distance_m) {
      nearest_distance_m = distance_m;
      nearest_arc_m = arc_m;
    }
  }
  progress_m_ = nearest_arc_m;
  const FloorPoint target = point_at(std::min(progress_m_ + parameters_.look_ahead_m, length_m()));
  return wrap_to_two_pi(std::atan2(target.y_m - pose.y_m, target.x_m - pose.x_m));
}

}  // namespace leash::sim
