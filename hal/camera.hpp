#pragma once
// The gray camera on the pan servo.

#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"

namespace leash::hal {

/// Hands over each exposure once, so the controller never runs its vision twice on one image.
///
/// Status of a sample (value: CameraFrame; stamp_s is the exposure time, value.pan_angle_rad the pan servo angle
/// at exposure, radians relative to the robot's forward axis, counter-clockwise positive):
///   ok            a frame exposed since the previous read(); value.image points to it and stays valid until the
///                 next read()
///   stale         no new exposure since the previous read(); value.image is nullptr, stamp_s and pan_angle_rad
///                 are the last frame's, so its age stays known
///   out_of_range  not used: every driver converts its images to GrayImage
///   fault         capture failed (device lost, driver error); value.image is nullptr
/// hal/camera_frame_latch.hpp implements the ok-once-then-stale rule for drivers.
class Camera {
 public:
  virtual ~Camera() = default;

  /// The newest frame, at most once. Never throws and never waits for an exposure: the control loop is real-time.
  virtual Sample<CameraFrame> read() noexcept = 0;
};

}  // namespace leash::hal
