#include "firmware/vision/landmark_extractor.hpp"

#include "firmware/vision/azimuth.hpp"
#include "firmware/vision/gaussian_blur.hpp"
#include "firmware/vision/gradient.hpp"
#include "firmware/vision/log_polar.hpp"

namespace leash {

LandmarkExtractor::LandmarkExtractor(const VisionParameters& parameters) : parameters_(parameters) {}

void LandmarkExtractor::extract(const GrayImage& image, float compass_heading_rad, float pan_angle_rad,
                                BoundedVector<Landmark, kMaxLandmarksPerImage>& out) {
  out.clear();
  gradient_magnitude(image, gradient_);
  gaussian_blur(gradient_, parameters_.dog_narrow_sigma_px, scratch_, narrow_);
  gaussian_blur(gradient_, parameters_.dog_wide_sigma_px, scratch_, wide_);
  FloatImage& dog = narrow_;
  for (std::size_t i = 0; i < dog.values.size(); ++i) dog.values[i] -= wide_.values[i];

  find_salient_points(dog, parameters_, wide_, points_);  // the wide blur is spent: its storage is the workspace
  for (const SalientPoint& point : points_) {
    const auto x_px = static_cast<float>(point.x_px);
    out.push_back(Landmark{sample_log_polar_view(image, x_px, static_cast<float>(point.y_px), parameters_),
                           pixel_azimuth_rad(x_px, compass_heading_rad, pan_angle_rad), point.saliency});
  }
}

}  // namespace leash
