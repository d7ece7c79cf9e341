#pragma once
// A local view rounded to 8 bits per value, to rule out pairs of views that are far apart without comparing their
// floats: the sum of absolute differences of two 8-bit views is a few vector instructions (psadbw on x86, uabd and
// uadalp on arm64), a quarter of the memory to read, and it bounds the float sum from below.

#include <array>
#include <cstdint>

#include "firmware/vision/local_view.hpp"

namespace leash {

struct QuantisedLocalView {
  /// levels[i] = round(255 x values[i]) for values in [0, 1].
  std::array<std::uint8_t, LocalView::kSize> levels{};
  /// The largest |values[i] - levels[i] / 255| over the view: at most 1/510 for values in [0, 1]. Infinite when a
  /// value is outside [0, 1] or NaN, so the bound below rules nothing out for such a view.
  float max_error = 0.0F;
};

QuantisedLocalView quantised(const LocalView& view);

/// A lower bound of sum |x - w| over the 256 values of the two views the arguments were quantised from:
/// sum |level_x - level_w| / 255 - 256 x (max_error_x + max_error_w), by the triangle inequality value by value
/// (|x - w| >= |level_x - level_w| / 255 - error_x - error_w). It falls short of the true sum by at most about 2 for views
/// in [0, 1], and its own rounding is under 1e-4.
float sum_abs_difference_lower_bound(const QuantisedLocalView& x, const QuantisedLocalView& w);

}  // namespace leash
