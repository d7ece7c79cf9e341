#pragma once
// The hand-over rule every Camera::read() follows (hal/camera.hpp): a frame is ok once, then stale until the next
// exposure. Kept in one place so the V4L2 driver, the simulator's renderer and the test fakes cannot disagree.

#include "firmware/io/device_values.hpp"
#include "firmware/io/gray_image.hpp"
#include "firmware/io/sample.hpp"

namespace leash::hal {

class CameraFrameLatch {
 public:
  /// Records a new exposure; a frame not yet taken is superseded. The image is borrowed: it must stay unchanged
  /// from here until the take() after the one that delivers it.
  void expose(const GrayImage& image, float pan_angle_rad, double stamp_s) noexcept {
    frame_ = {CameraFrame{&image, pan_angle_rad}, stamp_s, SampleStatus::ok};
  }

  /// The frame exposed since the previous take(), or a stale sample without an image.
  Sample<CameraFrame> take() noexcept {
    const Sample<CameraFrame> delivered = frame_;
    frame_.value.image = nullptr;
    frame_.status = SampleStatus::stale;
    return delivered;
  }

 private:
  Sample<CameraFrame> frame_;  ///< stale with no image until the first exposure
};

}  // namespace leash::hal
