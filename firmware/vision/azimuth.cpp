#include "firmware/vision/azimuth.hpp"

#include <cmath>

#include "firmware/common/angles.hpp"
#include "firmware/io/gray_image.hpp"

namespace leash {

float pixel_azimuth_rad(float x_px, float compass_heading_rad, float pan_angle_rad) {
  constexpr float kCentreX_px = static_cast<float>(GrayImage::kWidth_px - 1) / 2.0F;
  const float offset_rad = std::atan((x_px - kCentreX_px) / GrayImage::focal_length_px());
  return wrap_to_two_pi(compass_heading_rad + pan_angle_rad - offset_rad);
}

}  // namespace leash
