#pragma once
// The gray images hung on the walls: generated abstract art (from a seed) or a binary PGM file. The camera samples
// them where its rays hit a picture.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/world/world_description.hpp"

namespace leash::sim {

/// Resolution of a picture texture: 1 cm texels, about what the camera resolves on a wall 1 m away; coarser
/// would blur close views, finer would only cost memory.
inline constexpr float kPicturePixelsPerMetre = 100.0F;

/// A gray image, row-major, row 0 at the top (as a PGM stores it).
struct GrayTexture {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> pixels;  ///< width_px * height_px levels

  std::uint8_t at(int x_px, int y_px) const {
    return pixels[static_cast<std::size_t>(y_px) * static_cast<std::size_t>(width_px) + static_cast<std::size_t>(x_px)];
  }

  /// Bilinear sample; u runs from the picture's left edge (0) to its right edge (1), v from its bottom edge (0)
  /// to its top (1). Values outside [0, 1] (or NaN) are clamped to the nearest edge. Needs a non-empty texture.
  std::uint8_t sample(float u, float v) const;
};

/// Deterministic abstract art like a museum poster: a background, then filled rectangles, disks and striped
/// panels, each of a gray level far from the previous one, so edges and corners are strong everywhere. Integer
/// geometry only: the same seed gives the same pixels on every platform. Sizes must be >= 1.
GrayTexture generate_picture(std::uint64_t seed, int width_px, int height_px);

/// Reads a binary PGM (magic P5, maxval 255). Throws std::runtime_error naming the file and the problem (cannot
/// open, not P5, bad header, maxval other than 255, truncated pixel data).
GrayTexture load_pgm(const std::string& path);

/// The texture of `picture`: generated from its seed at kPicturePixelsPerMetre, or loaded from its image_file.
/// Throws like load_pgm.
GrayTexture picture_texture(const WallPicture& picture);

}  // namespace leash::sim
