#pragma once
// Every tunable of the vision module, with its unit and default, in one place. The defaults follow the published
// place-cell setups (docs/design.md, Place cells): DoG on the gradient image, log-polar 16 x 16 between 5 and 21 px.

#include <cstddef>

namespace leash {

struct VisionParameters {
  /// Sigma of the narrow Gaussian of the difference of Gaussians on the gradient image. Coarse enough that fine
  /// texture (stripes, noise) does not make a crowd of near-equal maxima whose order a 1 px shift reshuffles:
  /// measured on rendered rooms, the share of points found again after a 1 degree turn of the camera is 0.73 with
  /// sigmas 1.0 / 2.5 px and 0.89 with 2.0 / 4.0 px (0.96 against 0.89 with no turn, only new pixel noise).
  float dog_narrow_sigma_px = 2.0F;
  /// Sigma of the wide Gaussian, subtracted from the narrow one. Must be larger than the narrow sigma; the ratio
  /// sets how much a corner or a blob stands out from a straight edge. At most kMaxBlurSigma_px (gaussian_blur.hpp).
  float dog_wide_sigma_px = 4.0F;
  /// Half-width of the square non-maximum-suppression window: a salient point is strictly larger than every
  /// other value within this Chebyshev distance, so two points are always further apart than this.
  int nms_radius_px = 4;
  /// Smallest DoG response, in gray fraction per pixel (gray levels scaled to [0, 1]), that counts as salient.
  /// With the default sigmas a straight step edge of contrast c responds with about 0.17 c and a right-angle
  /// corner with about 0.2 c (measured), so the default keeps corners of about 10 % contrast (25 gray levels) and
  /// more, and ignores sensor noise (uniform noise of +-7 gray levels on a flat image gives no point).
  float saliency_threshold = 0.02F;
  /// Largest ratio of the two principal curvatures of the DoG at a salient point (Lowe's edge test): rejects
  /// points on straight edges, which noise alone scatters along the edge and which no two views agree on.
  /// A clean right-angle corner measures 3.1. Measured on a 60-level rectangle with +-7 levels of noise
  /// (50 seeds): 10 (Lowe's SIFT value) lets 38 edge points through, 6 none, and both find the same corners.
  /// Must be >= 1.
  float max_curvature_ratio = 6.0F;
  /// How many of the strongest points one image contributes; clamped to kMaxSalientPointsPerImage (32).
  std::size_t max_points_per_image = 24;
  /// Radius of the innermost log-polar ring. The disc inside it, mostly the bright or dark spot the point sits
  /// on, carries little pattern and is left out. Must be > 0.
  float log_polar_inner_radius_px = 5.0F;
  /// Radius of the outermost ring. Points closer than this to the image border are not candidates, so every
  /// local view is sampled from real pixels. Must be larger than the inner radius.
  float log_polar_outer_radius_px = 21.0F;
};

}  // namespace leash
