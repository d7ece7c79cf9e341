#pragma once
// StreamSample / TelemetryEvent to the idlc-generated message structs. Sequences and strings point into the
// sample and `frame_id` (no copy, no allocation): the messages are valid while those live.

#include <cmath>
#include <cstdint>

#include "host/telemetry/telemetry_snapshot.hpp"
#include "leash_types.h"

namespace leash::telemetry {

/// builtin_interfaces/Time from seconds (negative and non-finite times become 0).
builtin_interfaces_msg_dds__Time_ to_time(double time_s);
double from_time(const builtin_interfaces_msg_dds__Time_& time);

/// The messages one StreamSample becomes.
struct StreamMessages {
  leash_msgs_msg_dds__ModelState_ model{};
  leash_msgs_msg_dds__LearningCounts_ counts{};
  sensor_msgs_msg_dds__Range_ range{};
  sensor_msgs_msg_dds__Joy_ joy{};
  geometry_msgs_msg_dds__Twist_ command{};
  geometry_msgs_msg_dds__Pose2D_ true_pose{};
  std::array<std::int32_t, kJoystickButtons> buttons{};
  std::array<float, kJoystickAxes> axes{};
};

/// The ultrasonic sensor's cone and limits, as sensor_msgs/Range reports them.
struct RangeSensorInfo {
  float field_of_view_rad = 0.26F;  ///< about 15 degrees, an HC-SR04-like cone
  float min_range_m = 0.02F;
  float max_range_m = 4.0F;
};

/// Fills `out` from `sample`. `sample` and `frame_id` must outlive `out`'s use.
void map_stream(StreamSample& sample, char* frame_id, const RangeSensorInfo& range, StreamMessages& out);

leash_msgs_msg_dds__PlaceCellRecruited_ map_place_cell_recruited(const TelemetryEvent& event, char* frame_id);
leash_msgs_msg_dds__ContextRecruited_ map_context_recruited(const TelemetryEvent& event, char* frame_id);
leash_msgs_msg_dds__CorrectionPhase_ map_correction_phase(const TelemetryEvent& event, char* frame_id);

}  // namespace leash::telemetry
