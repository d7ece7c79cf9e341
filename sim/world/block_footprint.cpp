#include "sim/world/block_footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace leash::sim {
namespace {

struct Interval {
  float low;
  float high;
};

Interval projected(const std::array<FloorPoint, 4>& corners, FloorPoint axis) {
  Interval interval{std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest()};
  for (const FloorPoint& corner : corners) {
    const float along = corner.x_m * axis.x_m + corner.y_m * axis.y_m;
    interval.low = std::min(interval.low, along);
    interval.high = std::max(interval.high, along);
  }
  return interval;
}

/// The footprint's two edge directions (unit vectors along its x and y sides).
std::array<FloorPoint, 2> edge_axes(const Block& block) {
  const float c = std::cos(block.yaw_rad);
  const float s = std::sin(block.yaw_rad);
  return {FloorPoint{c, s}, FloorPoint{-s, c}};
}

}  // namespace

std::array<FloorPoint, 4> footprint_corners(const Block& block) {
  const auto [along_x, along_y] = edge_axes(block);
  const float half_x = 0.5F * block.size_x_m;
  const float half_y = 0.5F * block.size_y_m;
  std::array<FloorPoint, 4> corners;
  static constexpr float kSigns[4][2] = {{-1.0F, -1.0F}, {1.0F, -1.0F}, {1.0F, 1.0F}, {-1.0F, 1.0F}};
  for (std::size_t n = 0; n < corners.size(); ++n) {
    const float dx = kSigns[n][0] * half_x;
    const float dy = kSigns[n][1] * half_y;
    corners[n] = {block.x_m + dx * along_x.x_m + dy * along_y.x_m, block.y_m + dx * along_x.y_m + dy * along_y.y_m};
  }
  return corners;
}

bool footprints_overlap(const Block& first, const Block& second) {
  const std::array<FloorPoint, 4> first_corners = footprint_corners(first);
  const std::array<FloorPoint, 4> second_corners = footprint_corners(second);
  const auto [first_x, first_y] = edge_axes(first);
  const auto [second_x, second_y] = edge_axes(second);
  for (const FloorPoint& axis : {first_x, first_y, second_x, second_y}) {
    const Interval a = projected(first_corners, axis);
    const Interval b = projected(second_corners, axis);
    if (a.high <= b.low + kContactToleranceM || b.high <= a.low + kContactToleranceM) return false;
  }
  return true;
}

bool footprint_meets_disk(const Block& block, FloorPoint centre, float radius_m) {
  const auto [along_x, along_y] = edge_axes(block);
  const float dx = centre.x_m - block.x_m;
  const float dy = centre.y_m - block.y_m;
  // The disk's centre in the block's frame, then the footprint's nearest point to it.
  const float local_x = dx * along_x.x_m + dy * along_x.y_m;
  const float local_y = dx * along_y.x_m + dy * along_y.y_m;
  const float gap_x = std::max(std::abs(local_x) - 0.5F * block.size_x_m, 0.0F);
  const float gap_y = std::max(std::abs(local_y) - 0.5F * block.size_y_m, 0.0F);
  return std::hypot(gap_x, gap_y) < radius_m - kContactToleranceM;
}

}  // namespace leash::sim
