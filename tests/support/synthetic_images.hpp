#pragma once
// Test scenes drawn pixel by pixel, so every expected corner and column is known exactly.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <span>

#include "firmware/io/gray_image.hpp"

namespace leash::test {

inline std::unique_ptr<GrayImage> uniform_image(std::uint8_t level) {
  auto image = std::make_unique<GrayImage>();
  image->pixels.fill(level);
  return image;
}

/// Sets pixels x in [x_begin, x_end), y in [y_begin, y_end) to `level`; the rectangle's outline then runs along
/// pixel boundaries, so its top-left corner is at (x_begin - 0.5, y_begin - 0.5) in pixel-centre coordinates.
inline void fill_rectangle(GrayImage& image, int x_begin, int y_begin, int x_end, int y_end, std::uint8_t level) {
  for (int y = y_begin; y < y_end; ++y) {
    for (int x = x_begin; x < x_end; ++x) image.at(x, y) = level;
  }
}

struct GaussianSpot {
  float dx_px;
  float dy_px;
  float sigma_px;
  float amplitude;  ///< gray levels added at the spot's centre; negative darkens
};

/// Adds the spots, placed relative to (x_px, y_px), which may be fractional: a sub-pixel shift of the scene.
inline void add_gaussian_spots(GrayImage& image, std::span<const GaussianSpot> spots, float x_px, float y_px) {
  for (int y = 0; y < GrayImage::kHeight_px; ++y) {
    for (int x = 0; x < GrayImage::kWidth_px; ++x) {
      float level = static_cast<float>(image.at(x, y));
      for (const GaussianSpot& spot : spots) {
        const float dx = static_cast<float>(x) - (x_px + spot.dx_px);
        const float dy = static_cast<float>(y) - (y_px + spot.dy_px);
        level += spot.amplitude * std::exp(-(dx * dx + dy * dy) / (2.0F * spot.sigma_px * spot.sigma_px));
      }
      image.at(x, y) = static_cast<std::uint8_t>(std::clamp(std::lround(level), 0L, 255L));
    }
  }
}

/// A xorshift generator: the same numbers on every platform, unlike the std distributions. `seed` must not be 0.
class Xorshift {
 public:
  explicit Xorshift(std::uint32_t seed) : state_(seed) {}
  /// A number in [0, bound).
  int next(int bound) {
    state_ ^= state_ << 13U;
    state_ ^= state_ >> 17U;
    state_ ^= state_ << 5U;
    return static_cast<int>(state_ % static_cast<std::uint32_t>(bound));
  }

 private:
  std::uint32_t state_;
};

/// Adds noise uniform in [-amplitude, amplitude] gray levels to every pixel, clamped to [0, 255].
inline void add_uniform_noise(GrayImage& image, std::uint32_t seed, int amplitude) {
  Xorshift random(seed);
  for (std::uint8_t& pixel : image.pixels) {
    const int level = static_cast<int>(pixel) + random.next(2 * amplitude + 1) - amplitude;
    pixel = static_cast<std::uint8_t>(std::clamp(level, 0, 255));
  }
}

/// A busy scene: `count` rectangles of random size, position and gray level on a gray background.
inline std::unique_ptr<GrayImage> random_rectangles_image(std::uint32_t seed, int count) {
  auto image = uniform_image(60);
  Xorshift random(seed);
  const auto next = [&random](int bound) { return random.next(bound); };
  for (int i = 0; i < count; ++i) {
    const int x = next(GrayImage::kWidth_px - 4);
    const int y = next(GrayImage::kHeight_px - 4);
    const int width = 3 + next(20);
    const int height = 3 + next(20);
    const auto level = static_cast<std::uint8_t>(next(256));
    fill_rectangle(*image, x, y, std::min(x + width, GrayImage::kWidth_px), std::min(y + height, GrayImage::kHeight_px),
                   level);
  }
  return image;
}

}  // namespace leash::test
