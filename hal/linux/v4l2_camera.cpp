#include "hal/linux/v4l2_camera.hpp"

#include <sys/stat.h>

#include <utility>

#include "hal/linux/gray_conversion.hpp"

namespace leash::hal {

V4l2Camera::V4l2Camera(std::string device, const Clock& clock, const V4l2CameraParameters& parameters)
    : device_(std::move(device)), clock_(clock), parameters_(parameters) {}

V4l2Camera::~V4l2Camera() {
  quit_.store(true);
  if (thread_.joinable()) thread_.join();
}

std::string V4l2Camera::open() {
  if (pan_servo_ == nullptr) return "camera " + device_ + ": no pan servo attached";
  struct stat status {};
  if (::stat(device_.c_str(), &status) != 0) return "camera " + device_ + ": no such device";
  if (!S_ISCHR(status.st_mode)) return "camera " + device_ + ": not a video device (not a character device)";
  if (!capture_.open(device_, cv::CAP_V4L2)) return "camera " + device_ + ": V4L2 capture cannot open it";
  capture_.set(cv::CAP_PROP_FRAME_WIDTH, parameters_.width_px);
  capture_.set(cv::CAP_PROP_FRAME_HEIGHT, parameters_.height_px);
  capture_.set(cv::CAP_PROP_FPS, parameters_.frame_rate_hz);
  thread_ = std::thread([this] { capture(); });
  return {};
}

std::string V4l2Camera::problem() const {
  const std::lock_guard lock(mutex_);
  return problem_;
}

void V4l2Camera::capture() {
  cv::Mat picture;
  while (!quit_.load()) {
    if (!capture_.read(picture)) {
      const std::lock_guard lock(mutex_);
      problem_ = "camera " + device_ + ": capture failed (device lost?)";
      failed_.store(true);
      return;
    }
    const double stamp_s = clock_.now_s();
    if (!to_gray_image(picture, images_[static_cast<std::size_t>(filling_)]).empty()) {
      unconvertible_.fetch_add(1);
      continue;
    }
    captured_.fetch_add(1);
    const std::lock_guard lock(mutex_);
    std::swap(filling_, ready_);
    ready_stamp_s_ = stamp_s;
    fresh_ = true;
  }
}

Sample<CameraFrame> V4l2Camera::read() noexcept {
  if (failed_.load()) return {CameraFrame{nullptr, 0.0F}, last_stamp_s_, SampleStatus::fault};
  bool fresh = false;
  {
    const std::lock_guard lock(mutex_);
    if (fresh_) {
      std::swap(ready_, delivered_);
      last_stamp_s_ = ready_stamp_s_;
      fresh_ = false;
      fresh = true;
    }
  }
  if (fresh) {
    latch_.expose(images_[static_cast<std::size_t>(delivered_)], pan_servo_->read().value.angle_rad, last_stamp_s_);
  }
  return latch_.take();
}

}  // namespace leash::hal
