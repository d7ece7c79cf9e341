#pragma once
// Picking salient points on a saliency map (the DoG of the gradient image): local maxima above a threshold, away
// from the border, the strongest few.

#include <cstddef>

#include "firmware/common/bounded_vector.hpp"
#include "firmware/vision/float_image.hpp"
#include "firmware/vision/vision_parameters.hpp"

namespace leash {

inline constexpr std::size_t kMaxSalientPointsPerImage = 32;

struct SalientPoint {
  int x_px = 0;
  int y_px = 0;
  float saliency = 0.0F;  ///< the saliency map's value at the point
};

/// Fills `points` (cleared first) with the parameters.max_points_per_image strongest points of `saliency_map`
/// that are (a) at least parameters.saliency_threshold, (b) strictly greater than every other value within
/// parameters.nms_radius_px (Chebyshev), and (c) at least ceil(parameters.log_polar_outer_radius_px) from every
/// image border. Strongest first. The strict maximum means an exact plateau (a straight synthetic edge) gives no
/// point: it has no single location to report.
void find_salient_points(const FloatImage& saliency_map, const VisionParameters& parameters,
                         BoundedVector<SalientPoint, kMaxSalientPointsPerImage>& points);

}  // namespace leash
