#pragma once
// Remote teaching's DDS end (docs/telemetry.md, "Remote teaching"): a reader of rt/leash/remote_joy on a DDS
// Security participant, storing every command it receives into a RemoteJoyChannel. On the robot it runs in the
// DDS process (leash_telemetry_bridge), the channel in the memory it shares with the control process, so
// nothing a DDS peer does reaches the control loop but the commands themselves; the control thread reads them
// through RemoteJoystick. It refuses to exist without credentials.
//
// Participants without credentials from the same CA never match (governance: no unauthenticated participants;
// read and write access control on the topic), so their commands never reach the listener at all.

#include <dds/dds.h>

#include "host/telemetry/dds_participant.hpp"
#include "host/telemetry/remote_joy_channel.hpp"

namespace leash::telemetry {

class RemoteJoyReader {
 public:
  /// `participant.security` must be set: the robot's credentials (credentials_in(dir, "robot")). Throws
  /// std::runtime_error without them, naming a credential file that cannot be read, or when DDS cannot be set up.
  /// Marks the channel's reader up; `channel` must outlive this.
  RemoteJoyReader(const ParticipantParameters& participant, RemoteJoyChannel& channel);
  /// Marks the channel's reader down, then leaves the domain.
  ~RemoteJoyReader();
  RemoteJoyReader(const RemoteJoyReader&) = delete;
  RemoteJoyReader& operator=(const RemoteJoyReader&) = delete;

 private:
  // Cyclone's listener thread.
  static void on_data_available(dds_entity_t reader, void* channel);
  static void on_subscription_matched(dds_entity_t reader, dds_subscription_matched_status_t status, void* channel);

  RemoteJoyChannel& channel_;
  // Deleting the participant deletes the reader and waits for its listener, which writes the channel.
  Participant participant_;
};

}  // namespace leash::telemetry
