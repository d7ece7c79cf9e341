#include "firmware/vision/salient_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "firmware/vision/strongest.hpp"

namespace leash {

namespace {

// Below every saliency, so a pixel marked with it never suppresses a candidate.
constexpr float kNotCandidate = std::numeric_limits<float>::lowest();

bool is_strict_maximum_within(const FloatImage& map, int x_px, int y_px, int radius_px) {
  const float value = map.at(x_px, y_px);
  const int x_begin = std::max(x_px - radius_px, 0);
  const int x_end = std::min(x_px + radius_px, FloatImage::kWidth_px - 1);
  const int y_begin = std::max(y_px - radius_px, 0);
  const int y_end = std::min(y_px + radius_px, FloatImage::kHeight_px - 1);
  for (int y = y_begin; y <= y_end; ++y) {
    for (int x = x_begin; x <= x_end; ++x) {
      if ((x != x_px || y != y_px) && !(map.at(x, y) < value)) return false;
    }
  }
  return true;
}

// Lowe's edge test (SIFT, 2004) on the saliency map's Hessian: a ridge (a straight edge of the gradient image)
// curves strongly across and hardly along itself, so its points slide along the edge from one view to the next.
// tr^2 / det < (r + 1)^2 / r keeps points whose two principal curvatures are within a ratio r of each other.
bool is_corner_like(const FloatImage& map, int x_px, int y_px, float max_curvature_ratio) {
  const float centre = map.at(x_px, y_px);
  const float dxx = map.at(x_px + 1, y_px) - 2.0F * centre + map.at(x_px - 1, y_px);
  const float dyy = map.at(x_px, y_px + 1) - 2.0F * centre + map.at(x_px, y_px - 1);
  const float dxy = 0.25F * (map.at(x_px + 1, y_px + 1) - map.at(x_px + 1, y_px - 1) - map.at(x_px - 1, y_px + 1) +
                             map.at(x_px - 1, y_px - 1));
  const float trace = dxx + dyy;
  const float determinant = dxx * dyy - dxy * dxy;
  const float ratio_bound = (max_curvature_ratio + 1.0F) * (max_curvature_ratio + 1.0F) / max_curvature_ratio;
  return determinant > 0.0F && trace * trace < ratio_bound * determinant;
}

}  // namespace

void find_salient_points(const FloatImage& saliency_map, const VisionParameters& parameters, FloatImage& candidates,
                         BoundedVector<SalientPoint, kMaxSalientPointsPerImage>& points) {
  points.clear();
  // At least 1 px, so the 3 x 3 tests below stay inside the image.
  const int margin_px = std::max(static_cast<int>(std::ceil(parameters.log_polar_outer_radius_px)), 1);
  const int x_end = FloatImage::kWidth_px - margin_px;
  const int y_end = FloatImage::kHeight_px - margin_px;

  candidates.values.fill(kNotCandidate);
  for (int y = margin_px; y < y_end; ++y) {
    for (int x = margin_px; x < x_end; ++x) {
      const float value = saliency_map.at(x, y);
      // Cheapest test first: the threshold rejects most pixels.
      if (!(value >= parameters.saliency_threshold)) continue;
      if (!is_strict_maximum_within(saliency_map, x, y, 1)) continue;
      if (!is_corner_like(saliency_map, x, y, parameters.max_curvature_ratio)) continue;
      candidates.at(x, y) = value;
    }
  }

  for (int y = margin_px; y < y_end; ++y) {
    for (int x = margin_px; x < x_end; ++x) {
      const float value = candidates.at(x, y);
      if (value == kNotCandidate || !is_strict_maximum_within(candidates, x, y, parameters.nms_radius_px)) continue;
      insert_keeping_strongest(points, SalientPoint{x, y, value}, parameters.max_points_per_image);
    }
  }
}

}  // namespace leash
