#pragma once
// The robot's end of remote teaching (docs/telemetry.md, "Remote teaching"): a hal::Joystick fed by a DDS
// reader of rt/leash/remote_joy on a DDS Security participant. Remote teaching is off unless the runtime builds
// one of these; it refuses to exist without credentials.
//
//   Cyclone's listener thread: take the Joy sample, check its axes, store it in a LatestValue (wait-free)
//   control thread: read() takes the newest, judges its age (RemoteCommandGate), returns the sample
//
// read() is noexcept and never waits: no DDS call, no lock. Participants without credentials from the same CA
// never match (governance: no unauthenticated participants; read and write access control on the topic), so
// their commands never reach the listener at all.

#include <atomic>
#include <cstdint>

#include "hal/clock.hpp"
#include "hal/joystick.hpp"
#include "host/telemetry/dds_participant.hpp"
#include "host/telemetry/latest_value.hpp"
#include "host/telemetry/remote_command.hpp"

namespace leash::telemetry {

struct RemoteJoystickParameters {
  /// security must be set: the robot's credentials (credentials_in(dir, "robot")).
  ParticipantParameters participant;
  RemoteCommandLimits limits;
};

class RemoteJoystick final : public hal::Joystick {
 public:
  /// Stamps are moved to `control_clock` (the loop's), ages are judged on the wall clock. Throws
  /// std::runtime_error without credentials or when DDS cannot be set up.
  RemoteJoystick(const RemoteJoystickParameters& parameters, const hal::Clock& control_clock);
  ~RemoteJoystick() override = default;
  RemoteJoystick(const RemoteJoystick&) = delete;
  RemoteJoystick& operator=(const RemoteJoystick&) = delete;

  Sample<JoystickState> read() noexcept override;

  /// Any thread.
  RemoteJoystickCounters counters() const noexcept;
  /// Writers of rt/leash/remote_joy matched so far (after authentication and access control).
  std::uint32_t matched_writers() const;

 private:
  static void on_data_available(dds_entity_t reader, void* self);

  const hal::Clock& control_clock_;
  RemoteCommandGate gate_;
  LatestValue<RemoteCommand> newest_;
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> refused_{0};
  std::atomic<std::uint64_t> accepted_{0};
  std::atomic<std::uint64_t> ignored_{0};
  // Last, so it is deleted first: deleting the participant deletes the reader and waits for its listener, which
  // writes the members above.
  Participant participant_;
  dds_entity_t reader_ = 0;
};

}  // namespace leash::telemetry
