#pragma once
// Picking salient points on a saliency map (the DoG of the gradient image): corner-like local maxima above a
// threshold, away from the border, the strongest few.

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

/// Fills `points` (cleared first) with the parameters.max_points_per_image strongest salient points of
/// `saliency_map`, strongest first. A candidate is a pixel that is
///   (a) at least ceil(parameters.log_polar_outer_radius_px) from every image border,
///   (b) at least parameters.saliency_threshold,
///   (c) strictly greater than its 8 neighbours (an exact plateau, such as a straight synthetic edge, has no
///       single location and gives no candidate), and
///   (d) corner-like: its principal curvatures within parameters.max_curvature_ratio of each other.
/// A salient point is a candidate strictly stronger than every other candidate within parameters.nms_radius_px
/// (Chebyshev). Suppressing among candidates only means a noisy edge pixel beside a corner, itself rejected by
/// (d), cannot hide the corner. `candidates` is workspace, overwritten.
void find_salient_points(const FloatImage& saliency_map, const VisionParameters& parameters, FloatImage& candidates,
                         BoundedVector<SalientPoint, kMaxSalientPointsPerImage>& points);

}  // namespace leash
