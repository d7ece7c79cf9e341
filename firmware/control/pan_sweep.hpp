#pragma once
// Pan sweep scheduling: the camera visits K pan angles to build one panorama (DESIGN.md: K shots covering
// 360 degrees about once a second). The sweep goes back and forth (0..K-1, then K-1..0) so the servo never makes
// the long return swing, and a frame is used only when it was exposed with the servo settled on the target.

#include <array>
#include <cmath>
#include <cstddef>

#include "firmware/common/angles.hpp"
#include "firmware/io/command.hpp"
#include "firmware/io/device_values.hpp"

namespace leash {

inline constexpr std::size_t kMaxPanAngles = 12;

struct PanSweepParameters {
  /// The K pan angles relative to the robot's forward axis. The default six, 60 degrees apart, cover the circle
  /// with the camera's 70 degree field of view and 10 degrees of overlap.
  std::array<float, kMaxPanAngles> angles_rad{-2.6179939F, -1.5707964F, -0.5235988F, 0.5235988F, 1.5707964F, 2.6179939F};
  std::size_t angle_count = 6;  ///< K
  float servo_speed_radps = 6.0F;
  /// A frame whose pan angle at capture is further than this from the target is not used.
  float arrival_tolerance_rad = 0.03F;
};

class PanSweep {
 public:
  explicit PanSweep(const PanSweepParameters& parameters = {}) : parameters_(parameters) {}

  PanServoCommand command() const { return {target_rad(), parameters_.servo_speed_radps}; }
  float target_rad() const { return parameters_.angles_rad[position_]; }

  /// Whether `frame` is the shot the sweep is waiting for.
  bool wants(const CameraFrame& frame, const PanServoState& servo) const {
    return !servo.moving && std::fabs(wrap_to_pi(frame.pan_angle_rad - target_rad())) <= parameters_.arrival_tolerance_rad;
  }

  /// Moves to the next angle; returns true when that shot completed a panorama (K shots since the last one).
  /// A panorama is one pass across the K angles; the next pass starts where this one ended, shooting the end
  /// angle again without moving, so every panorama covers every angle once.
  bool advance() {
    const std::size_t count = parameters_.angle_count;
    if (++shots_ < count) {
      position_ = forward_ ? position_ + 1 : position_ - 1;
      return false;
    }
    shots_ = 0;
    forward_ = !forward_;
    return true;
  }

 private:
  PanSweepParameters parameters_;
  std::size_t position_ = 0;
  std::size_t shots_ = 0;
  bool forward_ = true;
};

}  // namespace leash
