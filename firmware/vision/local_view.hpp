#pragma once
// The "what" of a landmark (docs/design.md, Place cells): a 16 x 16 log-polar patch of gray levels around a salient
// point, normalised so that recognition depends on the pattern, not on the lighting.

#include <array>

namespace leash {

struct LocalView {
  static constexpr int kRings = 16;
  static constexpr int kSectors = 16;
  static constexpr int kSize = kRings * kSectors;

  /// Row-major by ring: values[ring * kSectors + sector]. Each value is in [0, 1].
  std::array<float, kSize> values{};
};

/// Min-max normalises raw samples into [0, 1]: the darkest sample becomes 0, the brightest 1.
/// A flat patch (range below 1e-6, in the samples' unit) becomes all 0.5: it holds no pattern, and mid-gray is
/// equally far from both extremes, so a flat patch looks neither like a dark nor like a bright one.
LocalView normalised_local_view(const std::array<float, LocalView::kSize>& raw_samples);

/// The landmark memory's match measure: 1 - mean |x - w| over the 256 values. 1 for identical views, 0 for
/// opposite ones (every value 0 in one view and 1 in the other).
float local_view_similarity(const LocalView& x, const LocalView& w);

}  // namespace leash
