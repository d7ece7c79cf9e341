#pragma once
// One landmark seen in one image: what it looks like and where it is around the robot.

#include "firmware/vision/local_view.hpp"

namespace leash {

struct Landmark {
  LocalView view;
  /// Compass-frame direction of the landmark from the camera, in [0, 2 pi), counter-clockwise positive
  /// (see pixel_azimuth_rad in firmware/vision/azimuth.hpp).
  float azimuth_rad = 0.0F;
  /// Difference-of-Gaussians response of the gradient image at the point, in gray fraction per pixel
  /// (gray levels scaled to [0, 1]); larger is more salient. Comparable across the images of a panorama.
  float saliency = 0.0F;
};

}  // namespace leash
