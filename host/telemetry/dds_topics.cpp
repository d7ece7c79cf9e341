#include "host/telemetry/dds_topics.hpp"

#include <stdexcept>
#include <string>

#include "host/telemetry/dds_participant.hpp"
#include "leash_types.h"

namespace leash::telemetry {

const std::array<TopicInfo, kTopicCount>& topics() {
  static const std::array<TopicInfo, kTopicCount> table{{
      {Topic::model_state, "rt/leash/model_state", &leash_msgs_msg_dds__ModelState__desc, TopicQos::stream},
      {Topic::learning_counts, "rt/leash/learning_counts", &leash_msgs_msg_dds__LearningCounts__desc, TopicQos::state},
      {Topic::ultrasonic, "rt/leash/ultrasonic", &sensor_msgs_msg_dds__Range__desc, TopicQos::stream},
      {Topic::joystick, "rt/leash/joy", &sensor_msgs_msg_dds__Joy__desc, TopicQos::stream},
      {Topic::command, "rt/leash/cmd_vel", &geometry_msgs_msg_dds__Twist__desc, TopicQos::stream},
      {Topic::true_pose, "rt/leash/true_pose", &geometry_msgs_msg_dds__Pose2D__desc, TopicQos::stream},
      {Topic::place_cell_recruited, "rt/leash/place_cell_recruited", &leash_msgs_msg_dds__PlaceCellRecruited__desc,
       TopicQos::event},
      {Topic::context_recruited, "rt/leash/context_recruited", &leash_msgs_msg_dds__ContextRecruited__desc,
       TopicQos::event},
      {Topic::correction_phase, "rt/leash/correction_phase", &leash_msgs_msg_dds__CorrectionPhase__desc,
       TopicQos::event},
      {Topic::telemetry_stats, "rt/leash/telemetry_stats", &leash_msgs_msg_dds__TelemetryStats__desc, TopicQos::state},
  }};
  return table;
}

dds_entity_t create_topic(dds_entity_t participant, const TopicInfo& info) {
  const std::string name(info.name);
  const dds_entity_t topic = dds_create_topic(participant, info.descriptor, name.c_str(), nullptr, nullptr);
  if (topic < 0) throw std::runtime_error(dds_error(("cannot create topic " + name).c_str(), topic));
  return topic;
}

dds_entity_t create_remote_joy_topic(dds_entity_t participant) {
  const std::string name(kRemoteJoyTopic);
  const dds_entity_t topic = dds_create_topic(participant, &sensor_msgs_msg_dds__Joy__desc, name.c_str(), nullptr, nullptr);
  if (topic < 0) throw std::runtime_error(dds_error(("cannot create topic " + name).c_str(), topic));
  return topic;
}

const TopicInfo& topic_info(Topic topic) { return topics()[static_cast<std::size_t>(topic)]; }

dds_qos_t* create_qos(TopicQos qos) {
  dds_qos_t* result = dds_create_qos();
  switch (qos) {
    case TopicQos::stream:
      dds_qset_reliability(result, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(result, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(result, DDS_DURABILITY_VOLATILE);
      break;
    case TopicQos::event:
      // A slow reader may hold the writer for at most 100 ms (on the publisher thread, never the control thread).
      dds_qset_reliability(result, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(result, DDS_HISTORY_KEEP_LAST, kEventHistoryDepth);
      dds_qset_durability(result, DDS_DURABILITY_TRANSIENT_LOCAL);
      // Cyclone keeps durability_service.history for late joiners (default keep-last 1), not the history QoS.
      dds_qset_durability_service(result, 0, DDS_HISTORY_KEEP_LAST, kEventHistoryDepth, DDS_LENGTH_UNLIMITED,
                                  DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
      break;
    case TopicQos::state:
      dds_qset_reliability(result, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
      dds_qset_history(result, DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(result, DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
  }
  return result;
}

dds_qos_t* create_recorder_qos(TopicQos qos) {
  dds_qos_t* result = create_qos(qos);
  dds_qset_history(result, DDS_HISTORY_KEEP_LAST, kRecorderHistoryDepth);
  return result;
}

}  // namespace leash::telemetry
