#include "sim/devices/gaussian_noise.hpp"

#include <cmath>
#include <numbers>

namespace leash::sim {

namespace {
// The top 53 bits fill a double's mantissa exactly.
constexpr double kUnitPerBit = 1.0 / 9007199254740992.0;  // 2^-53
}  // namespace

double GaussianNoise::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // u1 in (0, 1] keeps the logarithm finite; u2 in [0, 1) covers the circle once.
  const double u1 = static_cast<double>((bits_.next() >> 11U) + 1U) * kUnitPerBit;
  const double u2 = static_cast<double>(bits_.next() >> 11U) * kUnitPerBit;
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

}  // namespace leash::sim
