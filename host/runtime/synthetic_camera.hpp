#pragma once
// A camera without hardware, for the in-memory devices: one still, textured picture (blobs on a gradient, so the
// vision finds salient points and does its full work) exposed at frame_rate_hz on the clock, each delivered once.

#include "firmware/io/gray_image.hpp"
#include "hal/camera.hpp"
#include "hal/camera_frame_latch.hpp"
#include "hal/clock.hpp"
#include "hal/pan_servo.hpp"

namespace leash::runtime {

class SyntheticCamera final : public hal::Camera {
 public:
  /// Clock and pan servo (read for the pan angle at each exposure) must outlive the camera.
  SyntheticCamera(const hal::Clock& clock, hal::PanServo& pan_servo, double frame_rate_hz = 15.0);

  Sample<CameraFrame> read() noexcept override;

 private:
  const hal::Clock& clock_;
  hal::PanServo& pan_servo_;
  double frame_period_s_;
  double next_exposure_s_ = 0.0;
  GrayImage image_;
  hal::CameraFrameLatch latch_;
};

}  // namespace leash::runtime
