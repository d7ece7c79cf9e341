#include "host/telemetry/controller_adapter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace leash::telemetry {

static_assert(kJoystickAxes == JoystickState::kAxisCount, "ROS Joy carries every axis of the joystick");

void fill_stream_sample(const NavigatorState& state, std::span<const float> activities, std::size_t place_cell_count,
                        const SensorSnapshot& snapshot, const ControllerCommand& command, const DriveGeometry& drive,
                        StreamSample& out) {
  out.time_s = snapshot.time_s;
  ModelSample& model = out.model;
  const std::size_t count = std::min({place_cell_count, activities.size(), kMaxPlaceCells});
  model.place_cell_count = static_cast<std::uint32_t>(count);
  std::copy_n(activities.begin(), count, model.place_cell_activities.begin());
  std::fill(model.place_cell_activities.begin() + static_cast<std::ptrdiff_t>(count), model.place_cell_activities.end(), 0.0F);
  model.raw_winner = state.raw_winner;
  model.raw_winner_activity = state.raw_winner_activity;
  model.winner = state.competition.winner;
  model.winner_activity = state.competition.winner_activity;
  model.theta_d_rad = state.competition.desired_orientation_rad;
  model.heading_rad = state.heading_rad;
  model.active_context = state.evaluation.context.active;
  model.recognised_context = state.evaluation.context.recognised;
  model.active_context_inhibits = state.inhibited_in_active;
  model.interaction = state.interaction;
  model.obstacle_ahead = state.obstacle_ahead;
  model.gripper = static_cast<std::uint8_t>(state.gripper);
  model.similarity = state.evaluation.action.similarity;
  model.similarity_decreasing = state.evaluation.action.similarity_decreasing;
  model.wrong_action = state.evaluation.action.wrong;
  model.wrong_winner = state.evaluation.wrong_winner;
  model.any_wrong = state.evaluation.any_wrong;
  model.new_correction = state.evaluation.new_correction;
  model.context_changed = state.evaluation.context_changed;
  model.vigilance = state.evaluation.vigilance;
  model.recruit_couple = state.evaluation.recruit_couple;
  model.forward_mps = state.motion.forward_mps;
  model.turn_radps = state.motion.turn_radps;

  const RecruitmentCounters& counters = state.counters;
  out.counts = {counters.place_cells,      counters.contexts,          counters.corrections, counters.place_cells_full,
                counters.too_few_landmarks, counters.no_panorama, counters.contexts_full};

  out.range_m = snapshot.ultrasonic_range_m.ok() ? snapshot.ultrasonic_range_m.value
                                                 : std::numeric_limits<float>::quiet_NaN();
  const bool joystick = snapshot.joystick.ok() && snapshot.joystick.value.connected;
  for (std::size_t i = 0; i < kJoystickAxes; ++i) {
    out.joystick_axes[i] = joystick ? snapshot.joystick.value.axes[i] : 0.0F;
  }
  out.joystick_buttons = joystick ? snapshot.joystick.value.buttons & ((1U << kJoystickButtons) - 1U) : 0U;

  // The body motion the wheel command produces (the inverse of wheel_command), so a safety stop shows as zero.
  const float left_mps = command.wheels.left_radps * drive.wheel_radius_m;
  const float right_mps = command.wheels.right_radps * drive.wheel_radius_m;
  out.command_forward_mps = (left_mps + right_mps) / 2.0F;
  out.command_turn_radps = drive.track_width_m > 0.0F ? (right_mps - left_mps) / drive.track_width_m : 0.0F;
}

StepEvents EventDetector::detect(const NavigatorState& state) {
  StepEvents result;
  if (seen_any_ && state.time_s == last_time_s_) return result;
  seen_any_ = true;
  last_time_s_ = state.time_s;
  auto add = [&](EventKind kind, std::int32_t index) {
    TelemetryEvent& event = result.events[result.count++];
    event.kind = kind;
    event.time_s = state.time_s;
    event.index = index;
    event.active_context = state.evaluation.context.active;
    event.raw_winner = state.raw_winner;
    event.winner = state.competition.winner;
    event.heading_rad = state.heading_rad;
    event.obstacle_ahead = state.obstacle_ahead;
    event.gripper = static_cast<std::uint8_t>(state.gripper);
  };
  if (state.interaction && !interaction_) add(EventKind::correction_started, static_cast<std::int32_t>(++phases_));
  if (state.evaluation.context.recruited) add(EventKind::context_recruited, state.evaluation.context.active);
  if (state.recruited_place_cell != kNone) add(EventKind::place_cell_recruited, state.recruited_place_cell);
  if (!state.interaction && interaction_) add(EventKind::correction_ended, static_cast<std::int32_t>(phases_));
  interaction_ = state.interaction;
  return result;
}

}  // namespace leash::telemetry
