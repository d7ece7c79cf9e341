#include "firmware/vision/salient_points.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/vision/strongest.hpp"

namespace leash {

namespace {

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

}  // namespace

void find_salient_points(const FloatImage& saliency_map, const VisionParameters& parameters,
                         BoundedVector<SalientPoint, kMaxSalientPointsPerImage>& points) {
  points.clear();
  const int margin_px = static_cast<int>(std::ceil(parameters.log_polar_outer_radius_px));
  for (int y = margin_px; y < FloatImage::kHeight_px - margin_px; ++y) {
    for (int x = margin_px; x < FloatImage::kWidth_px - margin_px; ++x) {
      const float value = saliency_map.at(x, y);
      // The threshold test first: it rejects most pixels before the window scan.
      if (!(value >= parameters.saliency_threshold)) continue;
      // The 3 x 3 neighbourhood first: it rejects most of the rest before the full window.
      if (!is_strict_maximum_within(saliency_map, x, y, 1)) continue;
      if (!is_strict_maximum_within(saliency_map, x, y, parameters.nms_radius_px)) continue;
      insert_keeping_strongest(points, SalientPoint{x, y, value}, parameters.max_points_per_image);
    }
  }
}

}  // namespace leash
