#include "hal/linux/gray_conversion.hpp"

#include <opencv2/imgproc.hpp>

namespace leash::hal {

std::string to_gray_image(const cv::Mat& picture, GrayImage& out) {
  if (picture.empty()) return "empty picture";
  if (picture.depth() != CV_8U) return "not an 8-bit picture";
  cv::Mat gray;
  switch (picture.channels()) {
    case 1: gray = picture; break;
    case 3: cv::cvtColor(picture, gray, cv::COLOR_BGR2GRAY); break;
    case 4: cv::cvtColor(picture, gray, cv::COLOR_BGRA2GRAY); break;
    default: return "unsupported channel count " + std::to_string(picture.channels());
  }
  // The largest 4:3 rectangle about the centre.
  int width_px = gray.cols;
  int height_px = gray.rows;
  if (width_px * GrayImage::kHeight_px > height_px * GrayImage::kWidth_px) {
    width_px = height_px * GrayImage::kWidth_px / GrayImage::kHeight_px;
  } else {
    height_px = width_px * GrayImage::kHeight_px / GrayImage::kWidth_px;
  }
  if (width_px < GrayImage::kWidth_px || height_px < GrayImage::kHeight_px) {
    return "picture " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) + " is smaller than " +
           std::to_string(GrayImage::kWidth_px) + "x" + std::to_string(GrayImage::kHeight_px);
  }
  const cv::Mat cropped = gray(cv::Rect((gray.cols - width_px) / 2, (gray.rows - height_px) / 2, width_px, height_px));
  // Resized straight into the GrayImage's pixels: a Mat header over them, no copy.
  cv::Mat target(GrayImage::kHeight_px, GrayImage::kWidth_px, CV_8UC1, out.pixels.data());
  cv::resize(cropped, target, target.size(), 0.0, 0.0, cv::INTER_AREA);
  return {};
}

}  // namespace leash::hal
