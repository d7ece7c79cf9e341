#pragma once
// The V4L2 camera as the runtime sees it (v4l2_camera.hpp implements it): an interface without OpenCV, so a
// program can hold the camera the loadable module made (v4l2_camera_module.hpp) without OpenCV's headers.

#include <cstdint>
#include <string>

#include "hal/camera.hpp"
#include "hal/pan_servo.hpp"

namespace leash::hal {

class V4l2CameraDevice : public Camera {
 public:
  /// The servo the camera sits on; read on the control thread only (in read()), and it must outlive the camera. A
  /// separate call because the robot's devices are usually built after their camera (CanRobot takes it).
  virtual void attach_pan_servo(PanServo& pan_servo) noexcept = 0;
  /// Opens the device and starts the capture thread. Empty on success, else why, naming the device ("no such
  /// device" when the path does not exist). Needs the pan servo attached.
  virtual std::string open() = 0;
  virtual std::uint64_t captured() const noexcept = 0;
  virtual std::uint64_t unconvertible() const noexcept = 0;
  /// Why capture stopped; empty while it runs (any thread).
  virtual std::string problem() const = 0;
};

}  // namespace leash::hal
