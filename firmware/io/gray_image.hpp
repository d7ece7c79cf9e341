#pragma once
// The camera image format the controller works on: 8-bit gray, fixed size, row-major, no heap.
// Every camera (V4L2 on the robot, the ray-cast renderer in sim/) converts to this before step().

#include <array>
#include <cstdint>

namespace leash {

struct GrayImage {
  static constexpr int kWidth_px = 160;
  static constexpr int kHeight_px = 120;
  static constexpr float kHorizontalFieldOfView_rad = 1.2217305F;  ///< 70 degrees

  std::array<std::uint8_t, kWidth_px * kHeight_px> pixels{};

  std::uint8_t at(int x_px, int y_px) const { return pixels[static_cast<std::size_t>(y_px * kWidth_px + x_px)]; }
  std::uint8_t& at(int x_px, int y_px) { return pixels[static_cast<std::size_t>(y_px * kWidth_px + x_px)]; }

  /// Focal length of the pinhole model, from the field of view: f = (W / 2) / tan(FOV / 2).
  static float focal_length_px();
};

}  // namespace leash
