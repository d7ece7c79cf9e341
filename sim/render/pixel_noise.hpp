#pragma once
// The camera's per-pixel Gaussian noise, cheap enough for every pixel of every frame.
//
// Box-Muller (sim/world/gaussian_noise.hpp) costs a logarithm, a square root and a sine per two pixels: run on
// every pixel it took half the render time. So it runs kTableSize times, once, at construction, and each pixel
// draws one of those values with 12 bits of a SplitMix64 output (five draws per output, one table lookup each).
// Draws are independent from pixel to pixel and image to image; the table is shifted and scaled so that the
// noise has mean 0 and standard deviation sigma exactly; its tails stop near 3.5 sigma, where 4096 normal
// samples end, far beyond anything a corner detector with a 25-level threshold could notice.

#include <array>
#include <cstddef>
#include <cstdint>

#include "sim/world/splitmix64.hpp"

namespace leash::sim {

class PixelNoise {
 public:
  static constexpr int kDrawBits = 12;
  static constexpr std::size_t kTableSize = std::size_t{1} << kDrawBits;
  using Table = std::array<float, kTableSize>;

  /// Noise of standard deviation `sigma_gray` gray levels (>= 0).
  explicit PixelNoise(float sigma_gray);

  /// The draws of one image: the same seed gives the same sequence.
  class Stream {
   public:
    Stream(const Table& table, std::uint64_t seed) : table_(table), random_(seed) {}

    /// The next pixel's noise, in gray levels.
    float next() {
      if (draws_left_ == 0) {
        bits_ = random_.next();
        draws_left_ = kDrawsPerOutput;
      }
      const float value = table_[static_cast<std::size_t>(bits_ & (kTableSize - 1))];
      bits_ >>= kDrawBits;
      --draws_left_;
      return value;
    }

   private:
    static constexpr int kDrawsPerOutput = 64 / kDrawBits;
    const Table& table_;
    SplitMix64 random_;
    std::uint64_t bits_ = 0;
    int draws_left_ = 0;
  };

  Stream stream(std::uint64_t seed) const { return Stream(table_, seed); }

 private:
  Table table_{};
};

}  // namespace leash::sim
