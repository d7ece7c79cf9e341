#pragma once
// A float image the size of the camera image: the working format of the vision pipeline (gradient, blurs,
// difference of Gaussians). 75 KB each, so they live in a workspace the caller constructs once, never on the stack.

#include <array>
#include <cstddef>

#include "firmware/io/gray_image.hpp"

namespace leash {

struct FloatImage {
  static constexpr int kWidth_px = GrayImage::kWidth_px;
  static constexpr int kHeight_px = GrayImage::kHeight_px;

  std::array<float, static_cast<std::size_t>(kWidth_px * kHeight_px)> values{};

  float at(int x_px, int y_px) const { return values[static_cast<std::size_t>(y_px * kWidth_px + x_px)]; }
  float& at(int x_px, int y_px) { return values[static_cast<std::size_t>(y_px * kWidth_px + x_px)]; }
};

}  // namespace leash
