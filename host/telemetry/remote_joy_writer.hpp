#pragma once
// The teaching host's end of remote teaching: writes the pad's state as sensor_msgs/Joy on rt/leash/remote_joy,
// stamped on the wall clock (docs/telemetry.md, "Remote teaching"). `leash_telemetry teach` drives it from an
// evdev gamepad at 20 Hz.

#include <cstdint>
#include <string>

#include "firmware/io/device_values.hpp"
#include "host/telemetry/dds_participant.hpp"

namespace leash::telemetry {

class RemoteJoyWriter {
 public:
  /// The robot accepts only a participant with the teacher's credentials (participant.security); without them
  /// this still writes, to nobody who listens (the tests' intruder). Throws std::runtime_error on DDS errors.
  explicit RemoteJoyWriter(const ParticipantParameters& participant, std::string frame_id = "leash_teacher");
  RemoteJoyWriter(const RemoteJoyWriter&) = delete;
  RemoteJoyWriter& operator=(const RemoteJoyWriter&) = delete;

  /// One command: kJoystickAxes axes and kJoystickButtons buttons (bit i: button i). false on a DDS error.
  bool write(const JoystickState& state, double stamp_wall_s);
  std::uint32_t matched_readers() const;

 private:
  std::string frame_id_;
  Participant participant_;
  dds_entity_t writer_ = 0;
};

}  // namespace leash::telemetry
