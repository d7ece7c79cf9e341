#pragma once
// What each device measures, one plain struct per device, units in every name. A hal/ driver wraps these in
// Sample<> with a stamp and a status.

#include <array>
#include <cstdint>

#include "firmware/io/gray_image.hpp"

namespace leash {

struct PanServoState {
  float angle_rad = 0.0F;  ///< camera pan relative to the robot's forward axis, counter-clockwise positive
  bool moving = false;     ///< the servo has not yet settled on its last commanded angle
};

struct GripperState {
  float width_m = 0.0F;  ///< opening between the jaws
  bool holding = false;  ///< the jaws stopped on an object before reaching their commanded width
};

enum class WheelSide : std::uint8_t { left = 0, right = 1 };

struct WheelState {
  std::array<float, 2> position_rad{};     ///< encoder position, indexed by WheelSide
  std::array<float, 2> velocity_radps{};   ///< encoder velocity, indexed by WheelSide
};

struct JoystickState {
  static constexpr int kAxisCount = 4;
  /// Axes in [-1, 1]: kTurnAxis positive turns the robot counter-clockwise (left).
  std::array<float, kAxisCount> axes{};
  std::uint32_t buttons = 0;  ///< bit i set while button i is pressed
  bool connected = false;

  static constexpr int kTurnAxis = 0;
  bool pressed(int button) const { return ((buttons >> button) & 1U) != 0U; }
};

/// A camera frame: borrowed, not copied, for the duration of one step() call.
struct CameraFrame {
  const GrayImage* image = nullptr;
  float pan_angle_rad = 0.0F;  ///< pan servo angle when the image was exposed
};

}  // namespace leash
