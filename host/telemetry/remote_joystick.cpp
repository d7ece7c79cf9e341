#include "host/telemetry/remote_joystick.hpp"

#include <stdexcept>

#include "hal/linux/realtime_clock.hpp"
#include "host/telemetry/dds_topics.hpp"

namespace leash::telemetry {

namespace {

const ParticipantParameters& with_credentials(const ParticipantParameters& participant) {
  if (!participant.security) throw std::runtime_error("remote teaching needs DDS Security credentials");
  return participant;
}

}  // namespace

RemoteJoystick::RemoteJoystick(const RemoteJoystickParameters& parameters, const hal::Clock& control_clock)
    : control_clock_(control_clock), gate_(parameters.limits), participant_(with_credentials(parameters.participant)) {
  const dds_entity_t topic = create_remote_joy_topic(participant_.handle());
  dds_qos_t* qos = create_qos(kRemoteJoyQos);
  dds_listener_t* listener = dds_create_listener(this);
  dds_lset_data_available(listener, &RemoteJoystick::on_data_available);
  reader_ = dds_create_reader(participant_.handle(), topic, qos, listener);
  dds_delete_listener(listener);
  dds_delete_qos(qos);
  if (reader_ < 0) throw std::runtime_error(dds_error("cannot read rt/leash/remote_joy", reader_));
}

void RemoteJoystick::on_data_available(dds_entity_t reader, void* self) {
  auto& joystick = *static_cast<RemoteJoystick*>(self);
  while (true) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info{};
    if (dds_take(reader, samples, &info, 1, 1) <= 0) return;
    if (info.valid_data) {
      const RemoteCommand command = command_from_joy(*static_cast<const sensor_msgs_msg_dds__Joy_*>(samples[0]));
      joystick.received_.fetch_add(1, std::memory_order_relaxed);
      if (!command.has_axes || !command.in_range) joystick.refused_.fetch_add(1, std::memory_order_relaxed);
      joystick.newest_.store(command);
    }
    dds_return_loan(reader, samples, 1);
  }
}

Sample<JoystickState> RemoteJoystick::read() noexcept {
  const double now_wall_s = hal::realtime_now_s();
  RemoteCommand command;
  if (newest_.take(command)) {
    switch (gate_.take(command, now_wall_s, control_clock_.now_s())) {
      case CommandVerdict::accepted: accepted_.fetch_add(1, std::memory_order_relaxed); break;
      case CommandVerdict::stale: ignored_.fetch_add(1, std::memory_order_relaxed); break;
      case CommandVerdict::refused: break;  // counted on arrival
    }
  }
  return gate_.sample(now_wall_s);
}

RemoteJoystickCounters RemoteJoystick::counters() const noexcept {
  return {received_.load(std::memory_order_relaxed), refused_.load(std::memory_order_relaxed),
          accepted_.load(std::memory_order_relaxed), ignored_.load(std::memory_order_relaxed)};
}

std::uint32_t RemoteJoystick::matched_writers() const {
  dds_subscription_matched_status_t status{};
  if (dds_get_subscription_matched_status(reader_, &status) < 0) return 0;
  return status.current_count;
}

}  // namespace leash::telemetry
