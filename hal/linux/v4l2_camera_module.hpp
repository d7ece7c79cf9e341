#pragma once
// The V4L2 camera as a loadable module (libleash_v4l2_camera.so), opened with dlopen only when the config asks for
// a webcam. OpenCV's video capture links some 250 shared libraries (FFmpeg, GStreamer, ...: 300 MB): the runtime
// does not link them itself, so it runs without them where there is no webcam (the vcan VM, against the CAN
// bridge's frame file), and a robot needs them only with a camera.
//
// The module is looked for by its name in the program's RUNPATH (the build folder; $ORIGIN/../lib/leash when
// installed), then the usual library path (LD_LIBRARY_PATH, ld.so.cache).

#include <memory>
#include <string>

#include "hal/clock.hpp"
#include "hal/linux/v4l2_camera_device.hpp"

namespace leash::hal {

inline constexpr const char* kV4l2CameraModule = "libleash_v4l2_camera.so";

/// The module's one entry point: a new camera on `device`, or nullptr when it could not be made.
extern "C" using CreateV4l2Camera = V4l2CameraDevice* (*)(const char* device, const Clock* clock);
inline constexpr const char* kCreateV4l2CameraSymbol = "leash_create_v4l2_camera";

/// Keeps the module loaded as long as the camera lives.
class LoadedV4l2Camera {
 public:
  LoadedV4l2Camera() = default;
  ~LoadedV4l2Camera();
  LoadedV4l2Camera(const LoadedV4l2Camera&) = delete;
  LoadedV4l2Camera& operator=(const LoadedV4l2Camera&) = delete;

  /// Loads the module and makes the camera (not yet opened). Empty on success, else "camera DEVICE: why".
  std::string load(const std::string& device, const Clock& clock);
  V4l2CameraDevice* camera() const noexcept { return camera_.get(); }

 private:
  void* module_ = nullptr;
  std::unique_ptr<V4l2CameraDevice> camera_;  ///< destroyed before the module is closed
};

}  // namespace leash::hal
