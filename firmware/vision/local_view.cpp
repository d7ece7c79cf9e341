#include "firmware/vision/local_view.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace leash {

namespace {
constexpr float kFlatRange = 1e-6F;
constexpr float kFlatValue = 0.5F;
}  // namespace

LocalView normalised_local_view(const std::array<float, LocalView::kSize>& raw_samples) {
  const auto [min_it, max_it] = std::minmax_element(raw_samples.begin(), raw_samples.end());
  const float minimum = *min_it;
  const float range = *max_it - minimum;
  LocalView view;
  if (range < kFlatRange) {
    view.values.fill(kFlatValue);
    return view;
  }
  for (std::size_t i = 0; i < raw_samples.size(); ++i) view.values[i] = (raw_samples[i] - minimum) / range;
  return view;
}

float local_view_similarity(const LocalView& x, const LocalView& w) {
  // Eigen vectorises the reduction (a plain loop may not be reordered without -ffast-math): the place-cell update
  // runs this N_L x prototypes times per panorama.
  using View = Eigen::Map<const Eigen::Array<float, LocalView::kSize, 1>>;
  const float sum_abs_difference = (View(x.values.data()) - View(w.values.data())).abs().sum();
  return 1.0F - sum_abs_difference / static_cast<float>(LocalView::kSize);
}

}  // namespace leash
