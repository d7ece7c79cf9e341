#include "hal/linux/shared_frame_camera.hpp"

#include <cstring>

namespace leash::hal {

bool SharedFrameCamera::take_new_frame() noexcept {
  const SharedFrameLayout& layout = *mapping_.layout();
  const std::uint64_t before = layout.sequence.load(std::memory_order_acquire);
  if (before == 0 || before == last_sequence_) return false;
  if (before % 2 != 0) {
    ++counters_.torn;
    return false;
  }
  GrayImage& image = on_loan_ == &images_[0] ? images_[1] : images_[0];
  const double stamp_s = layout.stamp_s;
  const float pan_angle_rad = layout.pan_angle_rad;
  std::memcpy(image.pixels.data(), layout.pixels, image.pixels.size());
  std::atomic_thread_fence(std::memory_order_acquire);
  if (layout.sequence.load(std::memory_order_relaxed) != before) {
    ++counters_.torn;
    return false;
  }
  last_sequence_ = before;
  latch_.expose(image, pan_angle_rad, stamp_s);
  return true;
}

Sample<CameraFrame> SharedFrameCamera::read() noexcept {
  if (mapping_.layout() == nullptr) {
    bool opened = false;
    try {
      problem_ = mapping_.open_existing(path_);
      opened = problem_.empty();
    } catch (...) {  // the message could not be built: the file is still missing, only the reason is lost
    }
    if (!opened) {
      ++counters_.missing;
      on_loan_ = nullptr;
      return {CameraFrame{}, clock_.now_s(), SampleStatus::fault};
    }
  }
  const double now_s = clock_.now_s();
  if (take_new_frame()) {
    last_frame_or_check_s_ = now_s;
  } else if (now_s - last_frame_or_check_s_ > recheck_s_) {
    last_frame_or_check_s_ = now_s;
    if (mapping_.replaced(path_)) {
      mapping_.reset();
      last_sequence_ = 0;
    }
  }
  const Sample<CameraFrame> frame = latch_.take();
  on_loan_ = frame.value.image;
  if (frame.status == SampleStatus::ok) ++counters_.delivered;
  return frame;
}

}  // namespace leash::hal
