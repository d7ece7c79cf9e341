#include "host/telemetry/message_mapping.hpp"

#include <algorithm>

namespace leash::telemetry {

builtin_interfaces_msg_dds__Time_ to_time(double time_s) {
  if (!std::isfinite(time_s) || time_s < 0.0) return {0, 0};
  const double whole_s = std::floor(time_s);
  auto nanosec = static_cast<std::uint32_t>(std::llround((time_s - whole_s) * 1e9));
  auto sec = static_cast<std::int32_t>(whole_s);
  if (nanosec >= 1000000000U) {
    nanosec -= 1000000000U;
    ++sec;
  }
  return {sec, nanosec};
}

double from_time(const builtin_interfaces_msg_dds__Time_& time) {
  return static_cast<double>(time.sec) + static_cast<double>(time.nanosec) * 1e-9;
}

namespace {

std_msgs_msg_dds__Header_ header(double time_s, char* frame_id) { return {to_time(time_s), frame_id}; }

}  // namespace

void map_stream(StreamSample& sample, char* frame_id, const RangeSensorInfo& range, StreamMessages& out) {
  const ModelSample& model = sample.model;
  auto& m = out.model;
  m.header = header(sample.time_s, frame_id);
  const auto count = static_cast<std::uint32_t>(std::min<std::size_t>(model.place_cell_count, kMaxPlaceCells));
  m.place_cell_count = model.place_cell_count;
  m.place_cell_activities._maximum = static_cast<std::uint32_t>(kMaxPlaceCells);
  m.place_cell_activities._length = count;
  m.place_cell_activities._buffer = sample.model.place_cell_activities.data();
  m.place_cell_activities._release = false;
  m.raw_winner = model.raw_winner;
  m.raw_winner_activity = model.raw_winner_activity;
  m.winner = model.winner;
  m.winner_activity = model.winner_activity;
  m.theta_d = model.theta_d_rad;
  m.heading = model.heading_rad;
  m.active_context = model.active_context;
  m.recognised_context = model.recognised_context;
  m.active_context_inhibits = model.active_context_inhibits;
  m.interaction = model.interaction;
  m.obstacle_ahead = model.obstacle_ahead;
  m.gripper = model.gripper;
  m.similarity = model.similarity;
  m.similarity_decreasing = model.similarity_decreasing;
  m.wrong_action = model.wrong_action;
  m.wrong_winner = model.wrong_winner;
  m.any_wrong = model.any_wrong;
  m.new_correction = model.new_correction;
  m.context_changed = model.context_changed;
  m.vigilance = model.vigilance;
  m.recruit_couple = model.recruit_couple;
  m.forward_speed = model.forward_mps;
  m.turn_rate = model.turn_radps;

  const LearningCounts& counts = sample.counts;
  out.counts = {header(sample.time_s, frame_id), counts.place_cells, counts.contexts, counts.corrections,
                counts.place_cells_full, counts.too_few_landmarks, counts.no_panorama, counts.contexts_full};

  out.range.header = header(sample.time_s, frame_id);
  out.range.radiation_type = 0;  // ULTRASOUND
  out.range.field_of_view = range.field_of_view_rad;
  out.range.min_range = range.min_range_m;
  out.range.max_range = range.max_range_m;
  out.range.range = sample.range_m;

  out.axes = sample.joystick_axes;
  for (std::size_t i = 0; i < kJoystickButtons; ++i) {
    out.buttons[i] = static_cast<std::int32_t>((sample.joystick_buttons >> i) & 1U);
  }
  out.joy.header = header(sample.time_s, frame_id);
  out.joy.axes = {static_cast<std::uint32_t>(kJoystickAxes), static_cast<std::uint32_t>(kJoystickAxes),
                  out.axes.data(), false};
  out.joy.buttons = {static_cast<std::uint32_t>(kJoystickButtons), static_cast<std::uint32_t>(kJoystickButtons),
                     out.buttons.data(), false};

  out.command.linear = {sample.command_forward_mps, 0.0, 0.0};
  out.command.angular = {0.0, 0.0, sample.command_turn_radps};

  out.true_pose = {sample.true_x_m, sample.true_y_m, sample.true_heading_rad};
}

leash_msgs_msg_dds__PlaceCellRecruited_ map_place_cell_recruited(const TelemetryEvent& event, char* frame_id) {
  return {header(event.time_s, frame_id), event.index, event.heading_rad, event.active_context};
}

leash_msgs_msg_dds__ContextRecruited_ map_context_recruited(const TelemetryEvent& event, char* frame_id) {
  return {header(event.time_s, frame_id), event.index, event.raw_winner, event.obstacle_ahead, event.gripper};
}

leash_msgs_msg_dds__CorrectionPhase_ map_correction_phase(const TelemetryEvent& event, char* frame_id) {
  return {header(event.time_s, frame_id), event.kind == EventKind::correction_started,
          static_cast<std::uint32_t>(event.index), event.active_context, event.winner};
}

}  // namespace leash::telemetry
