#pragma once
// A wall picture's texture with its mip levels, sampled with a filter as wide as the pixel that sees it.
// Without it, a picture seen from a few metres puts several texels under one pixel, bilinear sampling picks
// whichever fall nearest the pixel's centre, and a sub-pixel change of viewpoint changes the image (aliasing): the
// vision's salient points and local views would then flicker as the robot turns, which no real camera's optics do.

#include <vector>

#include "sim/world/textures.hpp"

namespace leash::sim {

class MipmappedTexture {
 public:
  /// Level 0 is `base`; each next level averages 2 x 2 texels of the previous, down to 1 x 1.
  explicit MipmappedTexture(GrayTexture base);

  /// Trilinear sample at (u, v) (as GrayTexture::sample) for a pixel that covers `texels_per_pixel` texels of
  /// level 0 across: the two levels around log2 of it, blended.
  float sample(float u, float v, float texels_per_pixel) const;

  const GrayTexture& base() const { return levels_.front(); }

 private:
  std::vector<GrayTexture> levels_;
};

}  // namespace leash::sim
