#pragma once
// What the control thread hands to the telemetry publisher: plain, fixed-size, trivially copyable values, so a
// push is a copy into a preallocated slot. One StreamSample per control step; a TelemetryEvent when something
// was learned or a correction phase began or ended.

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace leash::telemetry {

/// The bound of the place-cell activity sequence on the wire (ModelState_.place_cell_activities).
inline constexpr std::size_t kMaxPlaceCells = 256;
inline constexpr std::size_t kJoystickAxes = 4;
inline constexpr std::size_t kJoystickButtons = 8;
inline constexpr std::int32_t kNoIndex = -1;

/// The recruitment and refusal counters of firmware/control/navigator.hpp.
struct LearningCounts {
  std::uint32_t place_cells = 0;
  std::uint32_t contexts = 0;
  std::uint32_t corrections = 0;
  std::uint32_t place_cells_full = 0;
  std::uint32_t too_few_landmarks = 0;
  std::uint32_t no_panorama = 0;
  std::uint32_t contexts_full = 0;

  bool operator==(const LearningCounts&) const = default;
};

struct ModelSample {
  std::uint32_t place_cell_count = 0;
  std::array<float, kMaxPlaceCells> place_cell_activities{};  ///< the first place_cell_count are meaningful
  std::int32_t raw_winner = kNoIndex;
  float raw_winner_activity = 0.0F;
  std::int32_t winner = kNoIndex;
  float winner_activity = 0.0F;
  float theta_d_rad = 0.0F;
  float heading_rad = 0.0F;
  std::int32_t active_context = kNoIndex;
  std::int32_t recognised_context = kNoIndex;
  std::uint32_t active_context_inhibits = 0;
  bool interaction = false;
  bool obstacle_ahead = false;
  std::uint8_t gripper = 0;  ///< GripperWidthClass: 0 open, 1 small, 2 big
  float similarity = 0.0F;
  float similarity_decreasing = 0.0F;
  float wrong_action = 0.0F;
  std::int32_t wrong_winner = kNoIndex;
  bool any_wrong = false;
  bool new_correction = false;
  bool context_changed = false;
  float vigilance = 0.0F;
  bool recruit_couple = false;
  float forward_mps = 0.0F;
  float turn_radps = 0.0F;
};

struct StreamSample {
  double time_s = 0.0;  ///< the controller's clock; becomes every message's header stamp
  ModelSample model;
  LearningCounts counts;
  /// Ultrasonic range; NaN when the sample was not ok (REP 117: not a valid reading).
  float range_m = 0.0F;
  std::array<float, kJoystickAxes> joystick_axes{};
  std::uint32_t joystick_buttons = 0;  ///< bit i: button i
  /// The body motion the wheel command asks for (zero after a safety stop).
  float command_forward_mps = 0.0F;
  float command_turn_radps = 0.0F;
  /// Ground truth: the simulator has it, the robot does not.
  bool has_true_pose = false;
  double true_x_m = 0.0;
  double true_y_m = 0.0;
  double true_heading_rad = 0.0;
};

enum class EventKind : std::uint8_t { place_cell_recruited, context_recruited, correction_started, correction_ended };

struct TelemetryEvent {
  EventKind kind = EventKind::place_cell_recruited;
  double time_s = 0.0;
  std::int32_t index = kNoIndex;  ///< the place cell, the context, or the 1-based correction phase
  std::int32_t active_context = kNoIndex;
  std::int32_t raw_winner = kNoIndex;
  std::int32_t winner = kNoIndex;
  float heading_rad = 0.0F;
  bool obstacle_ahead = false;
  std::uint8_t gripper = 0;
};

static_assert(std::is_trivially_copyable_v<StreamSample>);
static_assert(std::is_trivially_copyable_v<TelemetryEvent>);

}  // namespace leash::telemetry
