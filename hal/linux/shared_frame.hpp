#pragma once
// The camera's way from the CAN bridge (sim/bridge) to the controller-side process (leash_runtime); here in
// hal/linux so that side needs no simulator. On the robot the camera is a USB webcam
// (V4L2), not a CAN device, so the bridge cannot put its images on the bus; it renders them as SimCamera always
// does and hands each exposure over through a small file both processes map (put it on a tmpfs: /dev/shm, /tmp in
// the vcan VM). The file holds the newest frame only, guarded by a sequence lock: the writer makes the sequence odd,
// writes, makes it even; a reader that sees it odd or changed while copying skips that frame, as a webcam's driver
// drops a frame it could not take in time. What crosses is what a camera gives (pixels, the stamp of the exposure
// on CLOCK_MONOTONIC, the pan angle the servo had reached): no pose, no ground truth.

#include <atomic>
#include <cstdint>
#include <string>

#include "firmware/io/gray_image.hpp"

namespace leash::hal {

inline constexpr std::uint32_t kSharedFrameMagic = 0x4C534846U;  ///< "LSHF"
inline constexpr std::uint32_t kSharedFrameVersion = 1;

struct SharedFrameLayout {
  std::uint32_t magic = kSharedFrameMagic;
  std::uint32_t version = kSharedFrameVersion;
  std::atomic<std::uint64_t> sequence{0};  ///< even: the frame is whole; 0: nothing written yet
  double stamp_s = 0.0;                    ///< exposure time, CLOCK_MONOTONIC seconds
  float pan_angle_rad = 0.0F;
  std::uint8_t pixels[GrayImage::kWidth_px * GrayImage::kHeight_px];
};
static_assert(std::atomic<std::uint64_t>::is_always_lock_free, "the sequence is shared between processes");

/// A mapping of the frame file; unmapped on destruction.
class SharedFrameMapping {
 public:
  SharedFrameMapping() = default;
  ~SharedFrameMapping();
  SharedFrameMapping(const SharedFrameMapping&) = delete;
  SharedFrameMapping& operator=(const SharedFrameMapping&) = delete;

  /// Creates (truncating) the file and maps it for writing. Empty on success, else what failed and errno's text.
  std::string create(const std::string& path);
  /// Maps an existing file for reading; refuses a file of the wrong size, magic or version.
  std::string open_existing(const std::string& path);
  /// Whether the path now names another file than the one mapped (the bridge restarted) or none.
  bool replaced(const std::string& path) const noexcept;
  void reset() noexcept;
  SharedFrameLayout* layout() const noexcept { return layout_; }

 private:
  SharedFrameLayout* layout_ = nullptr;
  std::uint64_t inode_ = 0;
};

/// The bridge's side: publishes each exposure.
class SharedFrameWriter {
 public:
  /// Throws std::runtime_error when the file cannot be created.
  explicit SharedFrameWriter(const std::string& path);
  void publish(const GrayImage& image, float pan_angle_rad, double stamp_s) noexcept;
  std::uint64_t published() const noexcept { return published_; }

 private:
  SharedFrameMapping mapping_;
  std::uint64_t published_ = 0;
};

}  // namespace leash::hal
