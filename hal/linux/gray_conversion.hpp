#pragma once
// A camera picture (OpenCV's cv::Mat as V4L2 capture returns it) to the controller's fixed GrayImage
// (firmware/io/gray_image.hpp): to gray (ITU-R BT.601 weights, OpenCV's cvtColor), cropped about its centre to the
// image's 4:3 shape, then shrunk with pixel-area averaging (INTER_AREA, which does not alias fine texture into
// false landmarks). A 640x480 webcam frame becomes 160x120 by 4x4 averaging.
//
// The controller assumes a 70 degree horizontal field of view (GrayImage::kHorizontalFieldOfView_rad): a wider
// sensor crop changes that, so pick a camera mode of 4:3 shape.

#include <string>

#include <opencv2/core/mat.hpp>

#include "firmware/io/gray_image.hpp"

namespace leash::hal {

/// Writes `picture` into `out`. Accepts 8-bit pictures with 1 (gray), 3 (BGR) or 4 (BGRA) channels, at least
/// 160x120 after the crop; anything else leaves `out` untouched and returns why. Empty on success.
std::string to_gray_image(const cv::Mat& picture, GrayImage& out);

}  // namespace leash::hal
