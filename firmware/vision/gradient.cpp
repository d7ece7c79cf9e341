#include "firmware/vision/gradient.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace leash {

namespace {

constexpr int kW = GrayImage::kWidth_px;
constexpr int kH = GrayImage::kHeight_px;
// 1/8 makes the Sobel kernel a derivative per pixel; 1/255 maps gray levels to [0, 1].
constexpr float kSobelScale = 1.0F / (8.0F * 255.0F);

// One image row as floats with its edge pixel replicated on each side: padded[x + 1] is pixel x. The Sobel loop
// then reads x - 1 and x + 1 without a border test, and the compiler vectorises it.
using PaddedRow = std::array<float, kW + 2>;

PaddedRow padded_row(const GrayImage& image, int y_px) {
  PaddedRow row{};
  for (int x = 0; x < kW; ++x) row[static_cast<std::size_t>(x + 1)] = static_cast<float>(image.at(x, y_px));
  row.front() = row[1];
  row.back() = row[kW];
  return row;
}

}  // namespace

void gradient_magnitude(const GrayImage& image, FloatImage& magnitude) {
  for (int y = 0; y < kH; ++y) {
    const PaddedRow above = padded_row(image, std::max(y - 1, 0));
    const PaddedRow centre = padded_row(image, y);
    const PaddedRow below = padded_row(image, std::min(y + 1, kH - 1));
    float* out = magnitude.values.data() + y * kW;
    for (std::size_t x = 0; x < static_cast<std::size_t>(kW); ++x) {
      // padded index x is pixel x - 1, x + 2 is pixel x + 1.
      const float dx =
          (above[x + 2] + 2.0F * centre[x + 2] + below[x + 2]) - (above[x] + 2.0F * centre[x] + below[x]);
      const float dy =
          (below[x] + 2.0F * below[x + 1] + below[x + 2]) - (above[x] + 2.0F * above[x + 1] + above[x + 2]);
      out[x] = kSobelScale * std::sqrt(dx * dx + dy * dy);
    }
  }
}

}  // namespace leash
