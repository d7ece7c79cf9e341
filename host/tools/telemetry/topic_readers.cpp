#include "host/tools/telemetry/topic_readers.hpp"

#include <algorithm>
#include <stdexcept>

namespace leash::telemetry {

std::vector<TopicReader> create_topic_readers(const Participant& participant, const std::vector<std::string>& wanted) {
  for (const std::string& name : wanted) {
    const bool known =
        std::any_of(topics().begin(), topics().end(), [&](const TopicInfo& info) { return info.name == name; });
    if (!known) throw std::runtime_error("unknown topic " + name + " (leash_telemetry list shows them)");
  }
  std::vector<TopicReader> readers;
  for (const TopicInfo& info : topics()) {
    if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), info.name) == wanted.end()) continue;
    const dds_entity_t topic = create_topic(participant.handle(), info);
    dds_qos_t* qos = create_recorder_qos(info.qos);
    const dds_entity_t reader = dds_create_reader(participant.handle(), topic, qos, nullptr);
    dds_delete_qos(qos);
    if (reader < 0) throw std::runtime_error(dds_error(("cannot read " + std::string(info.name)).c_str(), reader));
    readers.push_back({&info, reader});
  }
  return readers;
}

bool all_matched(const std::vector<TopicReader>& readers) {
  for (const TopicReader& reader : readers) {
    dds_subscription_matched_status_t status{};
    if (dds_get_subscription_matched_status(reader.reader, &status) < 0 || status.current_count == 0) return false;
  }
  return true;
}

}  // namespace leash::telemetry
