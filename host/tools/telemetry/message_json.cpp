#include "host/tools/telemetry/message_json.hpp"

#include <cmath>

#include "host/telemetry/message_mapping.hpp"

namespace leash::telemetry {

namespace {

using nlohmann::json;

json header_json(const std_msgs_msg_dds__Header_& header) {
  return {{"stamp", {{"sec", header.stamp.sec}, {"nanosec", header.stamp.nanosec}}},
          {"frame_id", header.frame_id == nullptr ? "" : header.frame_id}};
}

/// NaN and infinities are not JSON: null stands for them.
json number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

template <class Sequence>
json sequence_json(const Sequence& sequence) {
  json values = json::array();
  for (std::uint32_t i = 0; i < sequence._length; ++i) values.push_back(number(sequence._buffer[i]));
  return values;
}

json model_state(const leash_msgs_msg_dds__ModelState_& m) {
  return {{"header", header_json(m.header)},
          {"place_cell_count", m.place_cell_count},
          {"place_cell_activities", sequence_json(m.place_cell_activities)},
          {"raw_winner", m.raw_winner},
          {"raw_winner_activity", number(m.raw_winner_activity)},
          {"winner", m.winner},
          {"winner_activity", number(m.winner_activity)},
          {"theta_d", number(m.theta_d)},
          {"heading", number(m.heading)},
          {"active_context", m.active_context},
          {"recognised_context", m.recognised_context},
          {"active_context_inhibits", m.active_context_inhibits},
          {"interaction", m.interaction},
          {"obstacle_ahead", m.obstacle_ahead},
          {"gripper", m.gripper},
          {"similarity", number(m.similarity)},
          {"similarity_decreasing", number(m.similarity_decreasing)},
          {"wrong_action", number(m.wrong_action)},
          {"wrong_winner", m.wrong_winner},
          {"any_wrong", m.any_wrong},
          {"new_correction", m.new_correction},
          {"context_changed", m.context_changed},
          {"vigilance", number(m.vigilance)},
          {"recruit_couple", m.recruit_couple},
          {"forward_speed", number(m.forward_speed)},
          {"turn_rate", number(m.turn_rate)}};
}

json learning_counts(const leash_msgs_msg_dds__LearningCounts_& m) {
  return {{"header", header_json(m.header)},         {"place_cells", m.place_cells},
          {"contexts", m.contexts},                   {"corrections", m.corrections},
          {"place_cells_full", m.place_cells_full},   {"too_few_landmarks", m.too_few_landmarks},
          {"no_panorama", m.no_panorama},             {"contexts_full", m.contexts_full}};
}

json range(const sensor_msgs_msg_dds__Range_& m) {
  return {{"header", header_json(m.header)},         {"radiation_type", m.radiation_type},
          {"field_of_view", number(m.field_of_view)}, {"min_range", number(m.min_range)},
          {"max_range", number(m.max_range)},         {"range", number(m.range)}};
}

json joy(const sensor_msgs_msg_dds__Joy_& m) {
  return {{"header", header_json(m.header)}, {"axes", sequence_json(m.axes)}, {"buttons", sequence_json(m.buttons)}};
}

json vector3(const geometry_msgs_msg_dds__Vector3_& v) { return {{"x", number(v.x)}, {"y", number(v.y)}, {"z", number(v.z)}}; }

json twist(const geometry_msgs_msg_dds__Twist_& m) { return {{"linear", vector3(m.linear)}, {"angular", vector3(m.angular)}}; }

json pose2d(const geometry_msgs_msg_dds__Pose2D_& m) {
  return {{"x", number(m.x)}, {"y", number(m.y)}, {"theta", number(m.theta)}};
}

json place_cell_recruited(const leash_msgs_msg_dds__PlaceCellRecruited_& m) {
  return {{"header", header_json(m.header)}, {"place_cell", m.place_cell}, {"heading", number(m.heading)},
          {"active_context", m.active_context}};
}

json context_recruited(const leash_msgs_msg_dds__ContextRecruited_& m) {
  return {{"header", header_json(m.header)}, {"context", m.context}, {"raw_winner", m.raw_winner},
          {"obstacle_ahead", m.obstacle_ahead}, {"gripper", m.gripper}};
}

json correction_phase(const leash_msgs_msg_dds__CorrectionPhase_& m) {
  return {{"header", header_json(m.header)}, {"started", m.started}, {"phase", m.phase},
          {"active_context", m.active_context}, {"winner", m.winner}};
}

json telemetry_stats(const leash_msgs_msg_dds__TelemetryStats_& m) {
  return {{"header", header_json(m.header)},     {"streams_queued", m.streams_queued},
          {"streams_dropped", m.streams_dropped}, {"events_queued", m.events_queued},
          {"events_dropped", m.events_dropped},   {"write_errors", m.write_errors},
          {"remote_received", m.remote_received}, {"remote_refused_out_of_range", m.remote_refused_out_of_range},
          {"remote_accepted", m.remote_accepted}, {"remote_ignored_stale", m.remote_ignored_stale}};
}

template <class Message>
const Message& as(const void* sample) {
  return *static_cast<const Message*>(sample);
}

}  // namespace

json message_json(Topic topic, const void* sample) {
  switch (topic) {
    case Topic::model_state: return model_state(as<leash_msgs_msg_dds__ModelState_>(sample));
    case Topic::learning_counts: return learning_counts(as<leash_msgs_msg_dds__LearningCounts_>(sample));
    case Topic::ultrasonic: return range(as<sensor_msgs_msg_dds__Range_>(sample));
    case Topic::joystick: return joy(as<sensor_msgs_msg_dds__Joy_>(sample));
    case Topic::command: return twist(as<geometry_msgs_msg_dds__Twist_>(sample));
    case Topic::true_pose: return pose2d(as<geometry_msgs_msg_dds__Pose2D_>(sample));
    case Topic::place_cell_recruited: return place_cell_recruited(as<leash_msgs_msg_dds__PlaceCellRecruited_>(sample));
    case Topic::context_recruited: return context_recruited(as<leash_msgs_msg_dds__ContextRecruited_>(sample));
    case Topic::correction_phase: return correction_phase(as<leash_msgs_msg_dds__CorrectionPhase_>(sample));
    case Topic::telemetry_stats: return telemetry_stats(as<leash_msgs_msg_dds__TelemetryStats_>(sample));
  }
  return nullptr;
}

}  // namespace leash::telemetry
