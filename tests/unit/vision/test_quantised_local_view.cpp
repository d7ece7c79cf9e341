#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

#include "firmware/vision/local_view.hpp"
#include "firmware/vision/quantised_local_view.hpp"
#include "tests/support/synthetic_view.hpp"

namespace leash {
namespace {

float exact_sum_abs_difference(const LocalView& x, const LocalView& w) {
  double sum = 0.0;
  for (std::size_t i = 0; i < x.values.size(); ++i) sum += std::fabs(double{x.values[i]} - double{w.values[i]});
  return static_cast<float>(sum);
}

TEST_CASE("quantised rounds each value to the nearest of 256 levels and says how far it rounded") {
  LocalView view;
  view.values.fill(0.0F);
  view.values[1] = 1.0F;
  view.values[2] = 0.5F;            // 127.5: rounds up
  view.values[3] = 100.4F / 255.0F;  // level 100, 0.4 / 255 away
  const QuantisedLocalView q = quantised(view);
  CHECK(q.levels[0] == 0);
  CHECK(q.levels[1] == 255);
  CHECK(q.levels[2] == 128);
  CHECK(q.levels[3] == 100);
  CHECK(q.max_error == Approx(0.5F / 255.0F).margin(1e-6));
  CHECK(q.max_error <= 1.0F / 510.0F + 1e-7F);
}

TEST_CASE("the quantised bound never exceeds sum |x - w| and is within about 2 of it") {
  int checked = 0;
  for (std::uint32_t a = 0; a < 40; ++a) {
    const LocalView x = test::synthetic_view(a);
    const QuantisedLocalView qx = quantised(x);
    for (std::uint32_t b = 0; b < 40; ++b) {
      // Views far apart, and views near each other (w = x nudged by under a level here and there).
      LocalView w = test::synthetic_view(1000 + b);
      if (b % 2 == 0) {
        w = x;
        for (std::size_t i = b; i < w.values.size(); i += 3) {
          w.values[i] = std::fmin(1.0F, w.values[i] + 0.003F * static_cast<float>(i % 5));
        }
      }
      const float exact = exact_sum_abs_difference(x, w);
      const float bound = sum_abs_difference_lower_bound(qx, quantised(w));
      CHECK(bound <= exact + 1e-4F);
      CHECK(bound >= exact - 2.01F);
      ++checked;
    }
  }
  CHECK(checked == 1600);
  // Identical views: the sum is 0, the bound at most 0.
  const QuantisedLocalView q = quantised(test::synthetic_view(3));
  CHECK(sum_abs_difference_lower_bound(q, q) <= 0.0F);
  // Opposite views: 256 levels apart by 255 each.
  LocalView dark;
  dark.values.fill(0.0F);
  LocalView bright;
  bright.values.fill(1.0F);
  CHECK(sum_abs_difference_lower_bound(quantised(dark), quantised(bright)) == 256.0F);
}

TEST_CASE("a view with a value outside [0, 1] or NaN gets a bound that rules nothing out") {
  LocalView bad;
  bad.values.fill(0.0F);
  bad.values[5] = std::numeric_limits<float>::quiet_NaN();
  LocalView high;
  high.values.fill(0.0F);
  high.values[7] = 3.0F;
  LocalView bright;
  bright.values.fill(1.0F);
  for (const LocalView& view : {bad, high}) {
    const QuantisedLocalView q = quantised(view);
    CHECK(std::isinf(q.max_error));
    CHECK_FALSE(sum_abs_difference_lower_bound(q, quantised(bright)) > 0.0F);
  }
}

}  // namespace
}  // namespace leash
