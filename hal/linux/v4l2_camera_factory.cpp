// The entry point of libleash_v4l2_camera.so (v4l2_camera_module.hpp).
#include <new>

#include "hal/linux/v4l2_camera.hpp"
#include "hal/linux/v4l2_camera_module.hpp"

extern "C" __attribute__((visibility("default"))) leash::hal::V4l2CameraDevice* leash_create_v4l2_camera(
    const char* device, const leash::hal::Clock* clock) {
  return new (std::nothrow) leash::hal::V4l2Camera(device, *clock);
}
