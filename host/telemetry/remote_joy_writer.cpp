#include "host/telemetry/remote_joy_writer.hpp"

#include <array>
#include <stdexcept>
#include <utility>

#include "host/telemetry/dds_topics.hpp"
#include "host/telemetry/message_mapping.hpp"
#include "host/telemetry/telemetry_snapshot.hpp"

namespace leash::telemetry {

RemoteJoyWriter::RemoteJoyWriter(const ParticipantParameters& participant, std::string frame_id)
    : frame_id_(std::move(frame_id)), participant_(participant) {
  const dds_entity_t topic = create_remote_joy_topic(participant_.handle());
  dds_qos_t* qos = create_qos(kRemoteJoyQos);
  writer_ = dds_create_writer(participant_.handle(), topic, qos, nullptr);
  dds_delete_qos(qos);
  if (writer_ < 0) throw std::runtime_error(dds_error("cannot write rt/leash/remote_joy", writer_));
}

bool RemoteJoyWriter::write(const JoystickState& state, double stamp_wall_s) {
  std::array<float, kJoystickAxes> axes{};
  for (std::size_t i = 0; i < kJoystickAxes; ++i) axes[i] = state.axes[i];
  std::array<std::int32_t, kJoystickButtons> buttons{};
  for (std::size_t i = 0; i < kJoystickButtons; ++i) buttons[i] = state.pressed(static_cast<int>(i)) ? 1 : 0;
  sensor_msgs_msg_dds__Joy_ joy{};
  joy.header.stamp = to_time(stamp_wall_s);
  joy.header.frame_id = frame_id_.data();
  joy.axes = {static_cast<std::uint32_t>(kJoystickAxes), static_cast<std::uint32_t>(kJoystickAxes), axes.data(), false};
  joy.buttons = {static_cast<std::uint32_t>(kJoystickButtons), static_cast<std::uint32_t>(kJoystickButtons),
                 buttons.data(), false};
  return dds_write(writer_, &joy) == DDS_RETCODE_OK;
}

std::uint32_t RemoteJoyWriter::matched_readers() const {
  dds_publication_matched_status_t status{};
  if (dds_get_publication_matched_status(writer_, &status) < 0) return 0;
  return status.current_count;
}

}  // namespace leash::telemetry
