#include "hal/linux/v4l2_camera_module.hpp"

#include <dlfcn.h>

namespace leash::hal {

LoadedV4l2Camera::~LoadedV4l2Camera() {
  camera_.reset();
  if (module_ != nullptr) dlclose(module_);
}

std::string LoadedV4l2Camera::load(const std::string& device, const Clock& clock) {
  module_ = dlopen(kV4l2CameraModule, RTLD_NOW | RTLD_LOCAL);
  if (module_ == nullptr) {
    const char* reason = dlerror();
    return "camera " + device + ": cannot load the V4L2 camera module: " + (reason != nullptr ? reason : "?");
  }
  const auto create = reinterpret_cast<CreateV4l2Camera>(dlsym(module_, kCreateV4l2CameraSymbol));
  if (create == nullptr) return "camera " + device + ": " + kV4l2CameraModule + " has no " + kCreateV4l2CameraSymbol;
  camera_.reset(create(device.c_str(), &clock));
  if (!camera_) return "camera " + device + ": the V4L2 camera module could not make the camera";
  return {};
}

}  // namespace leash::hal
