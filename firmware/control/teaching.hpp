#pragma once
// The teacher's side of the leash: the joystick is primary (docs/design.md, teacher). While its turn axis is
// deflected past a dead zone the robot is in an interaction phase (NI = 0) and the axis sets the turn rate.
// Gripper buttons command the gripper; the gripper's measured width gives the three GS neurons.

#include <cmath>
#include <cstdint>

#include "firmware/io/command.hpp"
#include "firmware/io/device_values.hpp"
#include "firmware/model/contexts.hpp"

namespace leash {

struct TeachingParameters {
  float dead_zone = 0.15F;               ///< |turn axis| above this is an interaction
  float max_turn_rate_radps = 1.0F;      ///< full deflection turns this fast
  int close_small_button = 0;
  int close_big_button = 1;
  int open_button = 2;
};

struct GripperParameters {
  float open_width_m = 0.10F;
  float big_object_width_m = 0.06F;      ///< jaws closed on a big object
  float small_object_width_m = 0.03F;    ///< jaws closed on a small object
  /// GS changes only once the width has stayed within steady_tolerance_m for this long (GripperClass).
  float settle_s = 0.2F;
  float steady_tolerance_m = 0.002F;
};

/// The teacher's turn command: the axis scaled to a turn rate, or nothing inside the dead zone / without a
/// connected, healthy joystick.
struct TeacherTurn {
  bool interaction = false;
  float turn_radps = 0.0F;
};

inline TeacherTurn teacher_turn(float turn_axis, const TeachingParameters& parameters) {
  if (!std::isfinite(turn_axis) || std::fabs(turn_axis) <= parameters.dead_zone) return {};
  const float axis = turn_axis > 1.0F ? 1.0F : (turn_axis < -1.0F ? -1.0F : turn_axis);
  return {true, axis * parameters.max_turn_rate_radps};
}

/// GS: the nominal width nearest to the measured one.
inline GripperWidthClass classify_gripper_width(float width_m, const GripperParameters& parameters) {
  const float to_open = std::fabs(width_m - parameters.open_width_m);
  const float to_big = std::fabs(width_m - parameters.big_object_width_m);
  const float to_small = std::fabs(width_m - parameters.small_object_width_m);
  if (to_small < to_big && to_small < to_open) return GripperWidthClass::small_object;
  if (to_big < to_open) return GripperWidthClass::big_object;
  return GripperWidthClass::open;
}

/// GS from the measured width, changed only when the jaws have come to rest. Jaws closing from open onto a small
/// object pass through the big object's width (0.35 s at 0.1 m/s): read as they move, the gripper would say "big"
/// for seven control steps at the very place where big and small send the robot different ways, and the contexts
/// of a big object would steer a robot that holds a small one.
class GripperClass {
 public:
  GripperWidthClass update(double time_s, float width_m, const GripperParameters& parameters) {
    if (!std::isfinite(width_m)) return class_;
    if (!has_reference_ || std::fabs(width_m - reference_m_) > parameters.steady_tolerance_m) {
      has_reference_ = true;
      reference_m_ = width_m;
      steady_since_s_ = time_s;
    }
    if (time_s - steady_since_s_ >= static_cast<double>(parameters.settle_s)) {
      class_ = classify_gripper_width(width_m, parameters);
    }
    return class_;
  }
  GripperWidthClass value() const { return class_; }

 private:
  GripperWidthClass class_ = GripperWidthClass::open;
  bool has_reference_ = false;
  float reference_m_ = 0.0F;
  double steady_since_s_ = 0.0;
};

/// Edge-triggered: a button acts on the step it goes down, so holding it does not re-command the gripper.
class GripperButtons {
 public:
  GripperCommand update(const JoystickState& joystick, const TeachingParameters& teaching,
                        const GripperParameters& gripper) {
    const std::uint32_t pressed_now = joystick.connected ? joystick.buttons : 0U;
    const std::uint32_t went_down = pressed_now & ~previous_;
    previous_ = pressed_now;
    auto is_down = [went_down](int button) { return button >= 0 && button < 32 && ((went_down >> button) & 1U) != 0U; };
    if (is_down(teaching.open_button)) return {GripperAction::open, gripper.open_width_m};
    if (is_down(teaching.close_big_button)) return {GripperAction::close_big, gripper.big_object_width_m};
    if (is_down(teaching.close_small_button)) return {GripperAction::close_small, gripper.small_object_width_m};
    return {};
  }

 private:
  std::uint32_t previous_ = 0;
};

}  // namespace leash
