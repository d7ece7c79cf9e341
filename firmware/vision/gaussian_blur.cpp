#include "firmware/vision/gaussian_blur.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace leash {

namespace {

constexpr int kW = FloatImage::kWidth_px;
constexpr int kH = FloatImage::kHeight_px;
constexpr int kMaxRadius_px = 12;
static_assert(kMaxRadius_px == static_cast<int>(3.0F * kMaxBlurSigma_px));

using Row = std::array<float, kW>;

struct Kernel {
  int radius_px = 0;
  std::array<float, kMaxRadius_px + 1> weights{};  ///< weights[|offset|], symmetric
};

Kernel gaussian_kernel(float sigma_px) {
  Kernel kernel;
  if (sigma_px <= 0.0F) {
    kernel.weights[0] = 1.0F;
    return kernel;
  }
  kernel.radius_px = std::min(static_cast<int>(std::ceil(3.0F * sigma_px)), kMaxRadius_px);
  float sum = 0.0F;
  for (int i = 0; i <= kernel.radius_px; ++i) {
    const float offset = static_cast<float>(i);
    const float weight = std::exp(-offset * offset / (2.0F * sigma_px * sigma_px));
    kernel.weights[static_cast<std::size_t>(i)] = weight;
    sum += i == 0 ? weight : 2.0F * weight;
  }
  for (float& weight : kernel.weights) weight /= sum;
  return kernel;
}

const float* row_at(const FloatImage& image, int y_px) { return image.values.data() + y_px * kW; }

// Both passes are sums of whole rows, out += w * (before + after), in this order of loops so the compiler
// vectorises the inner one: the horizontal pass shifts a padded copy of the row, the vertical pass takes rows above
// and below. The accumulator is a local row, which cannot alias the inputs.
void accumulate_symmetric(Row& sum, float weight, const float* before, const float* after) {
  for (std::size_t x = 0; x < sum.size(); ++x) sum[x] += weight * (before[x] + after[x]);
}

void blur_row(const float* in, const Kernel& kernel, float* out) {
  // The row with kMaxRadius_px replicated edge pixels on each side, so every tap reads inside the array.
  std::array<float, kW + 2 * kMaxRadius_px> padded{};
  std::fill(padded.begin(), padded.begin() + kMaxRadius_px, in[0]);
  std::copy(in, in + kW, padded.begin() + kMaxRadius_px);
  std::fill(padded.begin() + kMaxRadius_px + kW, padded.end(), in[kW - 1]);
  const float* centre = padded.data() + kMaxRadius_px;
  Row sum{};
  for (std::size_t x = 0; x < sum.size(); ++x) sum[x] = kernel.weights[0] * centre[x];
  for (int k = 1; k <= kernel.radius_px; ++k) {
    accumulate_symmetric(sum, kernel.weights[static_cast<std::size_t>(k)], centre - k, centre + k);
  }
  std::copy(sum.begin(), sum.end(), out);
}

void blur_column_pass(const FloatImage& in, const Kernel& kernel, int y_px, float* out) {
  const float* centre = row_at(in, y_px);
  Row sum{};
  for (std::size_t x = 0; x < sum.size(); ++x) sum[x] = kernel.weights[0] * centre[x];
  for (int k = 1; k <= kernel.radius_px; ++k) {
    accumulate_symmetric(sum, kernel.weights[static_cast<std::size_t>(k)], row_at(in, std::max(y_px - k, 0)),
                         row_at(in, std::min(y_px + k, kH - 1)));
  }
  std::copy(sum.begin(), sum.end(), out);
}

}  // namespace

void gaussian_blur(const FloatImage& input, float sigma_px, FloatImage& scratch, FloatImage& output) {
  const Kernel kernel = gaussian_kernel(sigma_px);
  for (int y = 0; y < kH; ++y) blur_row(row_at(input, y), kernel, scratch.values.data() + y * kW);
  for (int y = 0; y < kH; ++y) blur_column_pass(scratch, kernel, y, output.values.data() + y * kW);
}

}  // namespace leash
