#pragma once
// Separable Gaussian blur of a float image, the building block of the difference of Gaussians.

#include "firmware/vision/float_image.hpp"

namespace leash {

/// The kernel reaches 3 sigma; sigmas above this are truncated at 3 * kMaxBlurSigma_px = 12 px.
inline constexpr float kMaxBlurSigma_px = 4.0F;

/// Blurs `input` with a Gaussian of `sigma_px` (a kernel out to 3 sigma, normalised to sum 1) into `output`.
/// `scratch` holds the horizontal pass; `output` may be the same object as `input`, `scratch` may not be either.
/// The border replicates the edge pixels. sigma_px <= 0 copies the input.
void gaussian_blur(const FloatImage& input, float sigma_px, FloatImage& scratch, FloatImage& output);

}  // namespace leash
