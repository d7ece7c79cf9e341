#include "sim/render/pixel_noise.hpp"

#include <cmath>

#include "sim/world/gaussian_noise.hpp"

namespace leash::sim {

namespace {
/// The table's own seed: part of the noise model, like its shape, so a fixed constant. Each image's seed picks
/// its draws from it.
constexpr std::uint64_t kTableSeed = 0x5EED0F7AB1EULL;
}  // namespace

PixelNoise::PixelNoise(float sigma_gray) {
  GaussianNoise normal(kTableSeed);
  std::array<double, kTableSize> samples{};
  double sum = 0.0;
  for (double& sample : samples) {
    sample = normal.next();
    sum += sample;
  }
  const double mean = sum / static_cast<double>(kTableSize);
  double sum_of_squares = 0.0;
  for (const double sample : samples) sum_of_squares += (sample - mean) * (sample - mean);
  const double scale = sigma_gray / std::sqrt(sum_of_squares / static_cast<double>(kTableSize));
  for (std::size_t i = 0; i < kTableSize; ++i) table_[i] = static_cast<float>((samples[i] - mean) * scale);
}

}  // namespace leash::sim
