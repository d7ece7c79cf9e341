#pragma once
// Landmarks from one camera image: salient points of the gradient image (difference of Gaussians, corner test,
// non-maximum suppression, the strongest few), each with its log-polar local view and its compass-frame azimuth.

#include <cstddef>

#include "firmware/common/bounded_vector.hpp"
#include "firmware/io/gray_image.hpp"
#include "firmware/vision/float_image.hpp"
#include "firmware/vision/landmark.hpp"
#include "firmware/vision/salient_points.hpp"
#include "firmware/vision/vision_parameters.hpp"

namespace leash {

/// One landmark per salient point, so the same bound.
inline constexpr std::size_t kMaxLandmarksPerImage = kMaxSalientPointsPerImage;

/// Holds the float images of the pipeline (about 300 KB): construct it once, at start-up, outside the stack of
/// the control step; extract() then allocates nothing.
class LandmarkExtractor {
 public:
  explicit LandmarkExtractor(const VisionParameters& parameters = {});

  const VisionParameters& parameters() const { return parameters_; }
  /// The image points of the last extract(), in the order of its landmarks: for telemetry and tests.
  const BoundedVector<SalientPoint, kMaxSalientPointsPerImage>& salient_points() const { return points_; }

  /// Fills `out` (cleared first) with the landmarks of `image`, strongest first, at most
  /// parameters().max_points_per_image. `compass_heading_rad` and `pan_angle_rad` are the robot heading and the
  /// camera pan when the image was exposed (see pixel_azimuth_rad for the azimuth convention).
  void extract(const GrayImage& image, float compass_heading_rad, float pan_angle_rad,
               BoundedVector<Landmark, kMaxLandmarksPerImage>& out);

 private:
  VisionParameters parameters_;
  FloatImage gradient_;
  FloatImage narrow_;   ///< gradient blurred with the narrow sigma, then the DoG in place
  FloatImage wide_;     ///< gradient blurred with the wide sigma, then the salient-point candidates
  FloatImage scratch_;  ///< the horizontal pass of each blur
  BoundedVector<SalientPoint, kMaxSalientPointsPerImage> points_;
};

}  // namespace leash
