#pragma once
// First step of saliency: where the gray level changes.

#include "firmware/io/gray_image.hpp"
#include "firmware/vision/float_image.hpp"

namespace leash {

/// Sobel gradient magnitude of `image`, in gray fraction per pixel (gray levels scaled to [0, 1], Sobel
/// normalised by 1/8): a step of contrast c gives c/2 on each of the two pixels beside it. The border replicates
/// the edge pixels, so the image frame itself is not an edge.
void gradient_magnitude(const GrayImage& image, FloatImage& magnitude);

}  // namespace leash
