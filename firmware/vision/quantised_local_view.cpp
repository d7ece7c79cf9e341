#include "firmware/vision/quantised_local_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace leash {

namespace {
constexpr float kLevels = 255.0F;
}  // namespace

QuantisedLocalView quantised(const LocalView& view) {
  QuantisedLocalView result;
  for (std::size_t i = 0; i < view.values.size(); ++i) {
    const float value = view.values[i];
    if (!(value >= 0.0F && value <= 1.0F)) {
      result.levels[i] = 0;
      result.max_error = std::numeric_limits<float>::infinity();
      continue;
    }
    result.levels[i] = static_cast<std::uint8_t>(value * kLevels + 0.5F);
    result.max_error = std::max(result.max_error, std::fabs(value - static_cast<float>(result.levels[i]) / kLevels));
  }
  return result;
}

float sum_abs_difference_lower_bound(const QuantisedLocalView& x, const QuantisedLocalView& w) {
  // Written as the compilers' sum-of-absolute-differences idiom, which they vectorise at -O2.
  std::uint32_t levels_apart = 0;
  for (std::size_t i = 0; i < x.levels.size(); ++i) {
    const int difference = int{x.levels[i]} - int{w.levels[i]};
    levels_apart += static_cast<std::uint32_t>(difference < 0 ? -difference : difference);
  }
  return static_cast<float>(levels_apart) / kLevels -
         static_cast<float>(LocalView::kSize) * (x.max_error + w.max_error);
}

}  // namespace leash
