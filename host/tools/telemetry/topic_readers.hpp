#pragma once
// The host tools' readers of leash's topics (topics() in host/telemetry/dds_topics.hpp), one per topic, with the
// recorder's QoS: every sample that arrives is kept until taken.

#include <string>
#include <vector>

#include "host/telemetry/dds_participant.hpp"
#include "host/telemetry/dds_topics.hpp"

namespace leash::telemetry {

struct TopicReader {
  const TopicInfo* info = nullptr;
  dds_entity_t reader = 0;
};

/// A reader on `participant` for each topic in `wanted` (every topic when empty). Throws std::runtime_error for a
/// name that is not one of leash's topics, or with Cyclone's reason when a reader cannot be made.
std::vector<TopicReader> create_topic_readers(const Participant& participant, const std::vector<std::string>& wanted);

/// True once every reader has matched at least one writer.
bool all_matched(const std::vector<TopicReader>& readers);

}  // namespace leash::telemetry
