#include "firmware/vision/log_polar.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "firmware/common/angles.hpp"

namespace leash {

namespace {

float bilinear_gray(const GrayImage& image, float x_px, float y_px) {
  const float x = std::clamp(x_px, 0.0F, static_cast<float>(GrayImage::kWidth_px - 1));
  const float y = std::clamp(y_px, 0.0F, static_cast<float>(GrayImage::kHeight_px - 1));
  const int x0 = static_cast<int>(x);
  const int y0 = static_cast<int>(y);
  const int x1 = std::min(x0 + 1, GrayImage::kWidth_px - 1);
  const int y1 = std::min(y0 + 1, GrayImage::kHeight_px - 1);
  const float fx = x - static_cast<float>(x0);
  const float fy = y - static_cast<float>(y0);
  const float top = (1.0F - fx) * static_cast<float>(image.at(x0, y0)) + fx * static_cast<float>(image.at(x1, y0));
  const float bottom =
      (1.0F - fx) * static_cast<float>(image.at(x0, y1)) + fx * static_cast<float>(image.at(x1, y1));
  return (1.0F - fy) * top + fy * bottom;
}

}  // namespace

LocalView sample_log_polar_view(const GrayImage& image, float x_px, float y_px, const VisionParameters& parameters) {
  const float inner_px = parameters.log_polar_inner_radius_px;
  const float ring_ratio =
      std::pow(parameters.log_polar_outer_radius_px / inner_px, 1.0F / static_cast<float>(LocalView::kRings - 1));
  std::array<float, LocalView::kSectors> cosines{};
  std::array<float, LocalView::kSectors> sines{};
  for (int sector = 0; sector < LocalView::kSectors; ++sector) {
    const float angle_rad = kTwoPi * static_cast<float>(sector) / static_cast<float>(LocalView::kSectors);
    cosines[static_cast<std::size_t>(sector)] = std::cos(angle_rad);
    sines[static_cast<std::size_t>(sector)] = std::sin(angle_rad);
  }
  std::array<float, LocalView::kSize> samples{};
  float radius_px = inner_px;
  for (int ring = 0; ring < LocalView::kRings; ++ring) {
    for (int sector = 0; sector < LocalView::kSectors; ++sector) {
      const auto s = static_cast<std::size_t>(sector);
      samples[static_cast<std::size_t>(ring * LocalView::kSectors + sector)] =
          bilinear_gray(image, x_px + radius_px * cosines[s], y_px + radius_px * sines[s]);
    }
    radius_px *= ring_ratio;
  }
  return normalised_local_view(samples);
}

}  // namespace leash
