#include "sim/render/mipmapped_texture.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace leash::sim {

namespace {

GrayTexture halved(const GrayTexture& finer) {
  GrayTexture coarser;
  coarser.width_px = std::max(1, finer.width_px / 2);
  coarser.height_px = std::max(1, finer.height_px / 2);
  coarser.pixels.resize(static_cast<std::size_t>(coarser.width_px * coarser.height_px));
  auto at = [&finer](int x, int y) {
    x = std::min(x, finer.width_px - 1);
    y = std::min(y, finer.height_px - 1);
    return static_cast<int>(finer.pixels[static_cast<std::size_t>(y * finer.width_px + x)]);
  };
  for (int y = 0; y < coarser.height_px; ++y) {
    for (int x = 0; x < coarser.width_px; ++x) {
      const int sum = at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1);
      coarser.pixels[static_cast<std::size_t>(y * coarser.width_px + x)] = static_cast<std::uint8_t>((sum + 2) / 4);
    }
  }
  return coarser;
}

}  // namespace

MipmappedTexture::MipmappedTexture(GrayTexture base) {
  levels_.push_back(std::move(base));
  while (levels_.back().width_px > 1 || levels_.back().height_px > 1) levels_.push_back(halved(levels_.back()));
}

float MipmappedTexture::sample(float u, float v, float texels_per_pixel) const {
  const float level = std::log2(std::max(texels_per_pixel, 1.0F));
  const auto finest = static_cast<std::size_t>(level);
  if (finest + 1 >= levels_.size()) return static_cast<float>(levels_.back().sample(u, v));
  const float blend = level - static_cast<float>(finest);
  const float fine = static_cast<float>(levels_[finest].sample(u, v));
  const float coarse = static_cast<float>(levels_[finest + 1].sample(u, v));
  return fine + blend * (coarse - fine);
}

}  // namespace leash::sim
