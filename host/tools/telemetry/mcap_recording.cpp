#include "host/tools/telemetry/mcap_recording.hpp"

#include <dds/ddsi/ddsi_serdata.h>

#include <chrono>

#include "host/tools/telemetry/ros2msg_schema.hpp"

namespace leash::telemetry {

namespace {

std::uint64_t now_ns() {
  const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(since_epoch).count());
}

}  // namespace

McapRecording::McapRecording(const std::string& path, const std::vector<TopicReader>& readers)
    : writer_(path, "ros2", "leash_telemetry") {
  for (const TopicReader& reader : readers) {
    const std::string type = ros2_type_name(reader.info->descriptor->m_typename);
    const std::uint16_t schema = writer_.add_schema(type, "ros2msg", ros2msg_schema(type));
    // The DDS name, as ROS 2 tools show a topic (rt/leash/x is /leash/x to them).
    const std::string topic(reader.info->name);
    const std::string ros_topic = topic.rfind("rt/", 0) == 0 ? topic.substr(2) : topic;
    channels_.push_back({reader.reader, writer_.add_channel(schema, ros_topic, "cdr", {{"dds_topic", topic}})});
  }
}

std::size_t McapRecording::take_all() {
  constexpr std::uint32_t kBatch = 64;
  std::size_t taken = 0;
  for (const Channel& channel : channels_) {
    while (true) {
      ddsi_serdata* samples[kBatch] = {};
      dds_sample_info_t infos[kBatch];
      const dds_return_t count = dds_takecdr(channel.reader, samples, kBatch, infos, DDS_ANY_STATE);
      if (count <= 0) break;
      const std::uint64_t log_time_ns = now_ns();
      for (dds_return_t i = 0; i < count; ++i) {
        if (infos[i].valid_data) {
          payload_.resize(ddsi_serdata_size(samples[i]));
          ddsi_serdata_to_ser(samples[i], 0, payload_.size(), payload_.data());
          writer_.write_message(channel.id, 0, log_time_ns, static_cast<std::uint64_t>(infos[i].source_timestamp),
                                payload_.data(), payload_.size());
          ++taken;
        }
        ddsi_serdata_unref(samples[i]);
      }
    }
  }
  return taken;
}

}  // namespace leash::telemetry
