#include "host/runtime/synthetic_camera.hpp"

#include <cmath>
#include <cstdint>

namespace leash::runtime {

SyntheticCamera::SyntheticCamera(const hal::Clock& clock, hal::PanServo& pan_servo, double frame_rate_hz)
    : clock_(clock), pan_servo_(pan_servo), frame_period_s_(1.0 / frame_rate_hz) {
  for (int y = 0; y < GrayImage::kHeight_px; ++y) {
    for (int x = 0; x < GrayImage::kWidth_px; ++x) {
      // A horizontal gradient with a grid of bright and dark blobs 20 px apart.
      const float blob = std::cos(0.314F * static_cast<float>(x)) * std::cos(0.314F * static_cast<float>(y));
      image_.at(x, y) = static_cast<std::uint8_t>(std::lround(60.0F + 0.5F * static_cast<float>(x) + 60.0F * blob));
    }
  }
}

Sample<CameraFrame> SyntheticCamera::read() noexcept {
  const double now_s = clock_.now_s();
  if (now_s >= next_exposure_s_) {
    latch_.expose(image_, pan_servo_.read().value.angle_rad, now_s);
    next_exposure_s_ = now_s + frame_period_s_;
  }
  return latch_.take();
}

}  // namespace leash::runtime
