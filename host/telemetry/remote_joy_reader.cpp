#include "host/telemetry/remote_joy_reader.hpp"

#include <stdexcept>

#include "host/telemetry/dds_topics.hpp"

namespace leash::telemetry {

namespace {

const ParticipantParameters& with_credentials(const ParticipantParameters& participant) {
  if (!participant.security) throw std::runtime_error("remote teaching needs DDS Security credentials");
  return participant;
}

}  // namespace

RemoteJoyReader::RemoteJoyReader(const ParticipantParameters& participant, RemoteJoyChannel& channel)
    : channel_(channel), participant_(with_credentials(participant)) {
  const dds_entity_t topic = create_remote_joy_topic(participant_.handle());
  dds_qos_t* qos = create_qos(kRemoteJoyQos);
  dds_listener_t* listener = dds_create_listener(&channel_);
  dds_lset_data_available(listener, &RemoteJoyReader::on_data_available);
  dds_lset_subscription_matched(listener, &RemoteJoyReader::on_subscription_matched);
  const dds_entity_t reader = dds_create_reader(participant_.handle(), topic, qos, listener);
  dds_delete_listener(listener);
  dds_delete_qos(qos);
  if (reader < 0) throw std::runtime_error(dds_error("cannot read rt/leash/remote_joy", reader));
  channel_.reader_up.store(true);
}

RemoteJoyReader::~RemoteJoyReader() { channel_.reader_up.store(false); }

void RemoteJoyReader::on_data_available(dds_entity_t reader, void* channel) {
  auto& out = *static_cast<RemoteJoyChannel*>(channel);
  while (true) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info{};
    if (dds_take(reader, samples, &info, 1, 1) <= 0) return;
    if (info.valid_data) {
      const RemoteCommand command = command_from_joy(*static_cast<const sensor_msgs_msg_dds__Joy_*>(samples[0]));
      out.received.fetch_add(1, std::memory_order_relaxed);
      if (!command.has_axes || !command.in_range) out.refused_out_of_range.fetch_add(1, std::memory_order_relaxed);
      out.newest.store(command);
    }
    dds_return_loan(reader, samples, 1);
  }
}

void RemoteJoyReader::on_subscription_matched(dds_entity_t, dds_subscription_matched_status_t status, void* channel) {
  static_cast<RemoteJoyChannel*>(channel)->matched_writers.store(status.current_count);
}

}  // namespace leash::telemetry
