#pragma once
// The topics leash publishes, their types and QoS: one table shared by the publisher and the host tools, so
// both sides always agree. Names follow ROS 2's wire mapping (topic "rt/<name>", type <pkg>::msg::dds_::<Name>_).

#include <array>
#include <string_view>

#include <dds/dds.h>

namespace leash::telemetry {

enum class TopicQos {
  stream,  ///< best-effort, keep-last 1, volatile: a late sample is worthless
  event,   ///< reliable, keep-last kEventHistoryDepth, transient-local: a late subscriber gets the recent events
  state,   ///< reliable, keep-last 1, transient-local: a late subscriber gets the latest value
};

/// The writer keeps this many events for late subscribers.
inline constexpr int kEventHistoryDepth = 256;

enum class Topic { model_state, learning_counts, ultrasonic, joystick, command, true_pose, place_cell_recruited,
                   context_recruited, correction_phase, telemetry_stats };

struct TopicInfo {
  Topic topic;
  std::string_view name;  ///< the DDS topic name
  const dds_topic_descriptor_t* descriptor;
  TopicQos qos;
};

inline constexpr std::size_t kTopicCount = 10;
/// Every topic, indexed by Topic.
const std::array<TopicInfo, kTopicCount>& topics();
const TopicInfo& topic_info(Topic topic);

/// The DDS topic of `info` on `participant`, for its writers and readers. Throws std::runtime_error with Cyclone's
/// reason.
dds_entity_t create_topic(dds_entity_t participant, const TopicInfo& info);

/// Remote teaching (docs/telemetry.md): the teaching host publishes sensor_msgs/Joy here and the robot reads it,
/// both on DDS Security participants only (governance protects this topic). Not in topics(): that table is what
/// the robot publishes (the publisher writes every entry and the tools echo them), and this is a command to it.
/// Stream QoS: best-effort, keep-last 1, volatile. The sender repeats the whole pad state at 20 Hz, so a lost
/// sample is replaced 50 ms later and the robot's 200 ms age limit survives three lost in a row; a retransmitted
/// one would arrive late, be worth less than the next, and hold up the ones behind it.
inline constexpr std::string_view kRemoteJoyTopic = "rt/leash/remote_joy";
inline constexpr TopicQos kRemoteJoyQos = TopicQos::stream;
/// The remote-teaching topic (sensor_msgs/Joy) on `participant`, for its writer and its reader. Throws
/// std::runtime_error with Cyclone's reason.
dds_entity_t create_remote_joy_topic(dds_entity_t participant);

/// A reader that records or echoes keeps this many samples per topic, so a subscriber descheduled for a while
/// loses none: 200 s of a robot's 20 Hz, 1.6 s of a SIL run at full speed (2500 steps/s on a 2-core host).
/// History depth is a reader's own choice, and depth 1 would let a second sample overwrite the first before
/// the reader takes it. Cyclone allocates a sample when it arrives, so an idle reader holds none of this.
inline constexpr int kRecorderHistoryDepth = 4096;

/// A new QoS object for writers of `qos` and for readers that only want the latest value (free it with
/// dds_delete_qos).
dds_qos_t* create_qos(TopicQos qos);
/// create_qos with keep-last kRecorderHistoryDepth: for readers that must see every sample that arrives.
dds_qos_t* create_recorder_qos(TopicQos qos);

}  // namespace leash::telemetry
