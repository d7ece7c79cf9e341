#pragma once
// The robot's end of remote teaching on the control thread (docs/telemetry.md, "Remote teaching"): a
// hal::Joystick over the RemoteJoyChannel that RemoteJoyReader fills from DDS, on the robot from the DDS
// process through shared memory.
//
//   DDS process: RemoteJoyReader takes the Joy sample, checks its axes, stores it in the channel (lock-free)
//   control thread: read() takes the newest, judges its age (RemoteCommandGate), returns the sample
//
// read() is noexcept and never waits: no DDS call, no lock, no system call but the wall clock's vDSO read. With
// no reader behind the channel (the DDS process died or hangs and is being started again) it reads fault, so
// the controller ignores it and, while teaching, the supervisor holds the robot as for a teacher lost.

#include "hal/clock.hpp"
#include "hal/joystick.hpp"
#include "host/telemetry/remote_command.hpp"
#include "host/telemetry/remote_joy_channel.hpp"

namespace leash::telemetry {

class RemoteJoystick final : public hal::Joystick {
 public:
  /// Stamps are moved to `control_clock` (the loop's), ages are judged on the wall clock. `channel` and
  /// `control_clock` must outlive this.
  RemoteJoystick(RemoteJoyChannel& channel, const hal::Clock& control_clock, const RemoteCommandLimits& limits = {});

  Sample<JoystickState> read() noexcept override;

  /// Any thread.
  RemoteJoystickCounters counters() const noexcept { return channel_.counters(); }
  /// Writers of rt/leash/remote_joy matched so far (after authentication and access control).
  std::uint32_t matched_writers() const noexcept { return channel_.matched_writers.load(); }

 private:
  RemoteJoyChannel& channel_;
  const hal::Clock& control_clock_;
  RemoteCommandGate gate_;
};

}  // namespace leash::telemetry
