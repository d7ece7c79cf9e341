#pragma once
// hal::Camera on the frame file the CAN bridge writes (shared_frame.hpp): the camera of leash_runtime (camera
// source shared_frame) while the robot is simulated. Each new whole frame is copied out once and delivered once (CameraFrameLatch).
//
// Status: ok for a new frame; stale when none came since the last read (or none yet); fault while the file is
// missing or not a frame file (the bridge not started): it is looked for again at every read.

#include <array>
#include <cstdint>
#include <string>
#include <utility>

#include "firmware/io/gray_image.hpp"
#include "hal/camera.hpp"
#include "hal/camera_frame_latch.hpp"
#include "hal/clock.hpp"
#include "hal/linux/shared_frame.hpp"

namespace leash::hal {

class SharedFrameCamera final : public Camera {
 public:
  /// The clock stamps fault samples; it must outlive the camera.
  SharedFrameCamera(std::string path, const Clock& clock, double recheck_s = 1.0)
      : path_(std::move(path)), clock_(clock), recheck_s_(recheck_s) {}

  Sample<CameraFrame> read() noexcept override;

  struct Counters {
    std::uint64_t delivered = 0;  ///< frames handed to the controller
    std::uint64_t torn = 0;       ///< frames being written while copied, skipped
    std::uint64_t missing = 0;    ///< reads while the file was missing or wrong
  };
  const Counters& counters() const noexcept { return counters_; }
  /// Why the file cannot be read; empty once it can.
  const std::string& problem() const noexcept { return problem_; }

 private:
  bool take_new_frame() noexcept;

  std::string path_;
  const Clock& clock_;
  double recheck_s_;
  double last_frame_or_check_s_ = 0.0;
  SharedFrameMapping mapping_;
  std::string problem_;
  std::uint64_t last_sequence_ = 0;
  /// Two images: the one delivered by the last read() stays unchanged until the next read().
  std::array<GrayImage, 2> images_{};
  const GrayImage* on_loan_ = nullptr;
  CameraFrameLatch latch_;
  Counters counters_;
};

}  // namespace leash::hal
