#include "host/runtime/runtime_camera.hpp"

namespace leash::runtime {

RuntimeCamera::RuntimeCamera(const CameraConfig& config, const hal::Clock& clock) : config_(config), clock_(clock) {}

std::string RuntimeCamera::open(hal::PanServo& pan_servo) {
  switch (config_.source) {
    case CameraSource::v4l2: {
      if (std::string problem = v4l2_.load(config_.device, clock_); !problem.empty()) return problem;
      v4l2_.camera()->attach_pan_servo(pan_servo);
      if (std::string problem = v4l2_.camera()->open(); !problem.empty()) return problem;
      active_ = v4l2_.camera();
      return {};
    }
    case CameraSource::shared_frame:
      // The bridge may start after the runtime: a missing file is a fault sample, looked for again, and the
      // bring-up check reports it if it is still missing then.
      shared_frame_ = std::make_unique<hal::SharedFrameCamera>(config_.frame_file, clock_);
      active_ = shared_frame_.get();
      return {};
    case CameraSource::synthetic:
      synthetic_ = std::make_unique<SyntheticCamera>(clock_, pan_servo);
      active_ = synthetic_.get();
      return {};
  }
  return "camera: unknown source";
}

Sample<CameraFrame> RuntimeCamera::read() noexcept {
  if (active_ == nullptr) return {CameraFrame{}, clock_.now_s(), SampleStatus::fault};
  return active_->read();
}

std::string RuntimeCamera::problem() const {
  if (v4l2_.camera() != nullptr) return v4l2_.camera()->problem();
  if (shared_frame_) return shared_frame_->problem();
  return {};
}

std::string RuntimeCamera::report() const {
  if (v4l2_.camera() != nullptr) {
    return "camera_frames=" + std::to_string(v4l2_.camera()->captured()) +
           "\ncamera_unconvertible=" + std::to_string(v4l2_.camera()->unconvertible()) + "\n";
  }
  if (shared_frame_) {
    const auto& counters = shared_frame_->counters();
    return "camera_frames=" + std::to_string(counters.delivered) + "\ncamera_torn=" + std::to_string(counters.torn) +
           "\ncamera_missing_reads=" + std::to_string(counters.missing) + "\n";
  }
  return {};
}

}  // namespace leash::runtime
