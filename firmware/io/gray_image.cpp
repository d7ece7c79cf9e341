#include "firmware/io/gray_image.hpp"

#include <cmath>

namespace leash {

float GrayImage::focal_length_px() {
  return (static_cast<float>(kWidth_px) / 2.0F) / std::tan(kHorizontalFieldOfView_rad / 2.0F);
}

}  // namespace leash
