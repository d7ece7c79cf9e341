#include "sim/world/textures.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "host/memory_file/read_file.hpp"
#include "sim/world/splitmix64.hpp"

namespace leash::sim {
namespace {

// ---- sampling -----------------------------------------------------------------------------------------------

/// Clamps into [0, 1]; written with comparisons so that NaN lands on 0 instead of reaching an integer cast.
float clamp_unit_interval(float value) { return value > 0.0F ? (value < 1.0F ? value : 1.0F) : 0.0F; }

// ---- generation ---------------------------------------------------------------------------------------------

/// Each shape's level differs from the previous shape's by at least this much: strong edges for the corner
/// detector wherever shapes meet.
constexpr int kMinimumContrast = 100;

int contrasting_level(SplitMix64& random, int previous) {
  return previous >= 128 ? random.in_range(0, previous - kMinimumContrast)
                         : random.in_range(previous + kMinimumContrast, 255);
}

class Canvas {
 public:
  explicit Canvas(GrayTexture& texture) : texture_(texture) {}

  int width() const { return texture_.width_px; }
  int height() const { return texture_.height_px; }

  /// Paints every pixel of the clipped box [x0, x1) x [y0, y1) for which `level_at(x, y)` gives a level.
  template <typename LevelAt>
  void paint(int x0, int y0, int x1, int y1, LevelAt level_at) {
    for (int y = std::max(y0, 0); y < std::min(y1, height()); ++y) {
      for (int x = std::max(x0, 0); x < std::min(x1, width()); ++x) {
        const int level = level_at(x, y);
        if (level >= 0) texture_.pixels[static_cast<std::size_t>(y * width() + x)] = static_cast<std::uint8_t>(level);
      }
    }
  }

 private:
  GrayTexture& texture_;
};

/// Sizes are fractions of the picture, so a picture looks alike at any resolution.
int random_extent(SplitMix64& random, int full_px, int min_divisor, int max_divisor) {
  return random.in_range(std::max(1, full_px / min_divisor), std::max(1, full_px / max_divisor));
}

void paint_rectangle(Canvas& canvas, SplitMix64& random, int level) {
  const int width = random_extent(random, canvas.width(), 8, 2);
  const int height = random_extent(random, canvas.height(), 8, 2);
  const int x0 = random.in_range(-width / 2, canvas.width() - width / 2);
  const int y0 = random.in_range(-height / 2, canvas.height() - height / 2);
  canvas.paint(x0, y0, x0 + width, y0 + height, [level](int, int) { return level; });
}

void paint_disk(Canvas& canvas, SplitMix64& random, int level) {
  const int radius = random_extent(random, std::min(canvas.width(), canvas.height()), 10, 4);
  const int cx = random.in_range(0, canvas.width() - 1);
  const int cy = random.in_range(0, canvas.height() - 1);
  canvas.paint(cx - radius, cy - radius, cx + radius + 1, cy + radius + 1, [=](int x, int y) {
    const int dx = x - cx;
    const int dy = y - cy;
    return dx * dx + dy * dy <= radius * radius ? level : -1;
  });
}

/// A panel of parallel stripes, horizontal, vertical or diagonal, alternating `level` and a contrasting level.
void paint_stripes(Canvas& canvas, SplitMix64& random, int level) {
  const int width = random_extent(random, canvas.width(), 6, 2);
  const int height = random_extent(random, canvas.height(), 6, 2);
  const int x0 = random.in_range(0, canvas.width() - width);
  const int y0 = random.in_range(0, canvas.height() - height);
  static constexpr int kDirections[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  const int* direction = kDirections[random.in_range(0, 3)];
  const int period_px = random.in_range(4, 12);
  const int other_level = contrasting_level(random, level);
  // The offset keeps the projection non-negative so that the integer division does not fold stripes around 0.
  const int offset = canvas.width() + canvas.height();
  canvas.paint(x0, y0, x0 + width, y0 + height, [=](int x, int y) {
    const int projection = direction[0] * x + direction[1] * y + offset;
    return (projection / period_px) % 2 == 0 ? level : other_level;
  });
}

// ---- PGM ----------------------------------------------------------------------------------------------------

/// Largest side accepted from a file: far above any picture, low enough that a corrupt header cannot make us
/// allocate gigabytes.
constexpr int kMaximumPgmSidePx = 16384;

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw std::runtime_error(path + ": " + problem);
}

/// Reads the next header number: skips whitespace and # comments, then decimal digits.
int header_number(const std::string& bytes, std::size_t& position, const std::string& path, const char* what) {
  while (position < bytes.size()) {
    const unsigned char character = static_cast<unsigned char>(bytes[position]);
    if (character == '#') {
      while (position < bytes.size() && bytes[position] != '\n') ++position;
    } else if (std::isspace(character) != 0) {
      ++position;
    } else {
      break;
    }
  }
  // Above any valid width, height or maxval (65535), and far from overflowing.
  constexpr long kLargestHeaderNumber = 1'000'000;
  long value = 0;
  const std::size_t first_digit = position;
  while (position < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[position])) != 0) {
    value = value * 10 + (bytes[position] - '0');
    if (value > kLargestHeaderNumber) fail(path, std::string("PGM header: the ") + what + " is too large");
    ++position;
  }
  if (position == first_digit) fail(path, std::string("PGM header: expected the ") + what + ", found none");
  return static_cast<int>(value);
}

}  // namespace

std::uint8_t GrayTexture::sample(float u, float v) const {
  // Texel centres sit at (i + 0.5) / size, so u = 0 and u = 1 fall on the outer texels' outer edges.
  const float x = std::clamp(clamp_unit_interval(u) * static_cast<float>(width_px) - 0.5F, 0.0F,
                             static_cast<float>(width_px - 1));
  const float y = std::clamp((1.0F - clamp_unit_interval(v)) * static_cast<float>(height_px) - 0.5F, 0.0F,
                             static_cast<float>(height_px - 1));
  const int x0 = static_cast<int>(x);
  const int y0 = static_cast<int>(y);
  const int x1 = std::min(x0 + 1, width_px - 1);
  const int y1 = std::min(y0 + 1, height_px - 1);
  const float fx = x - static_cast<float>(x0);
  const float fy = y - static_cast<float>(y0);
  const float top = static_cast<float>(at(x0, y0)) * (1.0F - fx) + static_cast<float>(at(x1, y0)) * fx;
  const float bottom = static_cast<float>(at(x0, y1)) * (1.0F - fx) + static_cast<float>(at(x1, y1)) * fx;
  return static_cast<std::uint8_t>(std::lround(top * (1.0F - fy) + bottom * fy));
}

GrayTexture generate_picture(std::uint64_t seed, int width_px, int height_px) {
  GrayTexture texture{width_px, height_px, {}};
  SplitMix64 random(seed);
  int level = random.in_range(0, 255);
  texture.pixels.assign(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px),
                        static_cast<std::uint8_t>(level));
  Canvas canvas(texture);
  const int shape_count = random.in_range(10, 16);
  for (int shape = 0; shape < shape_count; ++shape) {
    level = contrasting_level(random, level);
    switch (random.in_range(0, 2)) {
      case 0: paint_rectangle(canvas, random, level); break;
      case 1: paint_disk(canvas, random, level); break;
      default: paint_stripes(canvas, random, level); break;
    }
  }
  return texture;
}

GrayTexture load_pgm(const std::string& path) {
  // The largest image accepted, with room for its header.
  constexpr std::size_t kMaxPgmBytes = static_cast<std::size_t>(kMaximumPgmSidePx) * kMaximumPgmSidePx + 4096;
  const FileBytes file = read_file(path, kMaxPgmBytes);
  if (!file.status.ok()) fail(path, "cannot read the image file (" + file.status.message + ")");
  const std::string bytes = as_text(file);
  if (bytes.size() < 2 || bytes[0] != 'P') fail(path, "not a PGM file (no P5 magic number)");
  if (bytes[1] != '5') fail(path, std::string("PGM magic P") + bytes[1] + ": only binary PGM (P5) is read");
  std::size_t position = 2;
  GrayTexture texture;
  texture.width_px = header_number(bytes, position, path, "width");
  texture.height_px = header_number(bytes, position, path, "height");
  const int maxval = header_number(bytes, position, path, "maxval");
  if (texture.width_px < 1 || texture.height_px < 1 || texture.width_px > kMaximumPgmSidePx ||
      texture.height_px > kMaximumPgmSidePx) {
    fail(path, "PGM size " + std::to_string(texture.width_px) + " x " + std::to_string(texture.height_px) +
                   " px is outside 1.." + std::to_string(kMaximumPgmSidePx));
  }
  if (maxval != 255) fail(path, "PGM maxval " + std::to_string(maxval) + ": only 8-bit PGM (maxval 255) is read");
  // Exactly one whitespace character separates the header from the pixels.
  if (position >= bytes.size() || std::isspace(static_cast<unsigned char>(bytes[position])) == 0) {
    fail(path, "PGM header: no whitespace after maxval");
  }
  ++position;
  const std::size_t expected = static_cast<std::size_t>(texture.width_px) * static_cast<std::size_t>(texture.height_px);
  const std::size_t available = bytes.size() - position;
  if (available < expected) {
    fail(path, "truncated PGM: " + std::to_string(available) + " of " + std::to_string(expected) + " pixel bytes");
  }
  const auto first = bytes.begin() + static_cast<std::ptrdiff_t>(position);
  texture.pixels.assign(first, first + static_cast<std::ptrdiff_t>(expected));
  return texture;
}

GrayTexture picture_texture(const WallPicture& picture) {
  if (!picture.image_file.empty()) return load_pgm(picture.image_file);
  const auto pixels_for = [](float length_m) {
    return std::max(1, static_cast<int>(std::lround(length_m * kPicturePixelsPerMetre)));
  };
  return generate_picture(picture.seed, pixels_for(picture.width_m), pixels_for(picture.height_m));
}

}  // namespace leash::sim
