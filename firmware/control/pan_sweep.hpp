#pragma once
// Pan sweep scheduling: the camera visits K pan angles to build one panorama (docs/design.md: K shots covering
// 360 degrees about once a second).
//
// The shots are aimed at fixed compass azimuths, not at fixed angles on the body: each pass is aligned with the
// compass heading just before its first shot, so a robot standing at a place sees the same K images whichever way
// it faces. With angles fixed on the body, a robot turned by half the spacing (30 degrees) sees every landmark at
// another place in the image, where the pinhole's stretch (up to 1.5 x at the edge of a 70 degree field of view)
// and the image border change its local view and whether it is among the image's strongest: measured on the
// Bullet platform, a place cell at its own spot answered 0.70 at its learned heading and 0.46 at 30 degrees from
// it. Within a pass the angles stay fixed on the body, so the servo settles for every shot even while the robot
// turns. Each pass is aimed once, just before its first shot. Passes go back and forth (ascending pan angle, then descending) so the servo never makes the long return
// swing, and a frame is used only when it was exposed with the servo settled on the target.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "firmware/common/angles.hpp"
#include "firmware/io/command.hpp"
#include "firmware/io/device_values.hpp"

namespace leash {

inline constexpr std::size_t kMaxPanAngles = 12;

struct PanSweepParameters {
  /// The K compass azimuths the camera's optical axis is aimed at (compass frame, radians). The default six,
  /// 60 degrees apart, cover the circle with the camera's 70 degree field of view and 10 degrees of overlap.
  std::array<float, kMaxPanAngles> azimuths_rad{0.0F, 1.0471976F, 2.0943951F, 3.1415927F, 4.1887902F, 5.2359878F};
  std::size_t angle_count = 6;  ///< K, from 1 to kMaxPanAngles (clamped)
  /// The servo's travel either side of straight ahead: an azimuth behind the robot, beyond it, is shot from the
  /// end stop (at most 10 degrees off with six azimuths and 170 degrees of travel).
  float travel_limit_rad = 2.9670597F;
  float servo_speed_radps = 6.0F;
  /// A frame whose pan angle at capture is further than this from the target is not used.
  float arrival_tolerance_rad = 0.03F;
};

class PanSweep {
 public:
  explicit PanSweep(const PanSweepParameters& parameters = {}) : parameters_(parameters) {
    aim(0.0F);
    aligned_ = false;
  }

  PanServoCommand command() const { return {target_rad(), parameters_.servo_speed_radps}; }
  /// The pan angle (on the body) of the shot the sweep waits for.
  float target_rad() const { return pass_rad_[forward_ ? shots_ : count() - 1 - shots_]; }

  /// Aims the pass about to start at the configured azimuths for a robot heading `heading_rad`: once per pass, on
  /// the first call after the previous pass completed (or after construction); the pass then keeps its angles on
  /// the body. Aiming once matters: an azimuth right behind the robot flips between the two end stops with every
  /// bit of compass noise, and a pass re-aimed at every step would chase it and never settle for a shot.
  void align(float heading_rad) {
    if (aligned_ || !std::isfinite(heading_rad)) return;
    aim(heading_rad);
    aligned_ = true;
  }

  /// Whether `frame` is the shot the sweep is waiting for.
  bool wants(const CameraFrame& frame, const PanServoState& servo) const {
    return !servo.moving && std::fabs(wrap_to_pi(frame.pan_angle_rad - target_rad())) <= parameters_.arrival_tolerance_rad;
  }

  /// Moves to the next angle; returns true when that shot completed a panorama (K shots since the last one).
  /// The next pass runs the other way, starting next to where this one ended.
  bool advance() {
    if (++shots_ < count()) return false;
    shots_ = 0;
    forward_ = !forward_;
    aligned_ = false;
    return true;
  }

 private:
  void aim(float heading_rad) {
    const float limit_rad = parameters_.travel_limit_rad;
    for (std::size_t k = 0; k < count(); ++k) {
      pass_rad_[k] = std::clamp(wrap_to_pi(parameters_.azimuths_rad[k] - heading_rad), -limit_rad, limit_rad);
    }
    std::sort(pass_rad_.begin(), pass_rad_.begin() + static_cast<std::ptrdiff_t>(count()));
  }

  std::size_t count() const { return std::clamp<std::size_t>(parameters_.angle_count, 1, kMaxPanAngles); }

  PanSweepParameters parameters_;
  std::array<float, kMaxPanAngles> pass_rad_{};  ///< this pass's pan angles, ascending
  std::size_t shots_ = 0;                        ///< shots taken in this pass
  bool forward_ = true;
  bool aligned_ = false;                         ///< this pass has been aimed
};

}  // namespace leash
