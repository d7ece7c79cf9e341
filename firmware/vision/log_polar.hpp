#pragma once
// The local view of a salient point: the gray image resampled on a log-polar grid around it. Log spacing gives
// the centre fine detail and the surround coarse context, as in the place-cell models of Gaussier et al.

#include "firmware/io/gray_image.hpp"
#include "firmware/vision/local_view.hpp"
#include "firmware/vision/vision_parameters.hpp"

namespace leash {

/// Samples `image` around (x_px, y_px) on LocalView::kRings rings, radius
///   r_i = inner * (outer / inner)^(i / (kRings - 1)),  i = 0 .. kRings - 1,
/// from parameters.log_polar_inner_radius_px to parameters.log_polar_outer_radius_px, and kSectors sectors at
/// angle 2 pi j / kSectors measured from the image +x axis towards +y (image rows grow downwards). Each value is a
/// bilinear interpolation of the gray levels; samples beyond the image take the nearest border pixel. The result
/// is normalised (normalised_local_view).
LocalView sample_log_polar_view(const GrayImage& image, float x_px, float y_px, const VisionParameters& parameters);

}  // namespace leash
