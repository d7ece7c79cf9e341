#pragma once
// The camera the config names (camera.source): the V4L2 webcam, the bridge's frame file, or the synthetic one.
// Built before the other devices (CanRobot takes the camera) and opened in configure(), once the pan servo exists.

#include <memory>
#include <string>

#include "hal/camera.hpp"
#include "hal/clock.hpp"
#include "hal/linux/shared_frame_camera.hpp"
#include "hal/linux/v4l2_camera_module.hpp"
#include "hal/pan_servo.hpp"
#include "host/runtime/runtime_config.hpp"
#include "host/runtime/synthetic_camera.hpp"

namespace leash::runtime {

class RuntimeCamera final : public hal::Camera {
 public:
  RuntimeCamera(const CameraConfig& config, const hal::Clock& clock);

  /// Opens the camera on `pan_servo` (which must outlive it); empty on success, else "camera ...: why".
  std::string open(hal::PanServo& pan_servo);
  Sample<CameraFrame> read() noexcept override;
  /// Why the camera gives no frames, when it says (a missing frame file, a lost device); empty otherwise.
  std::string problem() const;
  /// key=value lines of its counters.
  std::string report() const;

 private:
  CameraConfig config_;
  const hal::Clock& clock_;
  hal::LoadedV4l2Camera v4l2_;
  std::unique_ptr<hal::SharedFrameCamera> shared_frame_;
  std::unique_ptr<SyntheticCamera> synthetic_;
  hal::Camera* active_ = nullptr;
};

}  // namespace leash::runtime
