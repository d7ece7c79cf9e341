#pragma once
// The two non-linearities the paper's equations are written with.

namespace leash {

/// The Heaviside step with H0(0) = 0 (the paper, below Eq. 1): 1 for x > 0, else 0.
inline constexpr float heaviside0(float x) { return x > 0.0F ? 1.0F : 0.0F; }

/// The paper's [x]+ (below Eq. 8): x inside (0, 1), 0 below, 1 above.
inline constexpr float clamp_unit(float x) { return x <= 0.0F ? 0.0F : (x >= 1.0F ? 1.0F : x); }

}  // namespace leash
