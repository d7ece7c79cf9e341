#pragma once
// The teacher's joystick the config names, as the one hal::Joystick the RobotIo reads: the backend's own (the IO
// node's on CAN, the unplugged in-memory one), a host gamepad through evdev, or remote teaching over DDS Security
// (docs/telemetry.md, "Remote teaching"), which then replace it.
//
// Remote teaching's DDS reader runs in the DDS process (host/telemetry/telemetry_bridge.hpp); this joystick
// reads its channel once attach_remote() hands it over. With no fresh command (none yet, or the last one older
// than its age limit) it reads as a pad put down: ok, connected = false, neutral, stamped now (hal/joystick.hpp:
// the teacher letting go is no error), so the robot starts and runs before a teacher joins; the controller and
// the supervisor act on ok and connected only, so this is the same for them as stale. A refused command still
// reads out_of_range, and a DDS process that died or hangs (while it is started again) reads fault. Before
// attach_remote (leash_runtime check starts no DDS process) it reads as no teacher.

#include <memory>
#include <string>

#include "hal/clock.hpp"
#include "hal/joystick.hpp"
#include "hal/linux/evdev_gamepad.hpp"
#include "host/runtime/runtime_config.hpp"
#include "host/telemetry/remote_joy_channel.hpp"

namespace leash::telemetry {
class RemoteJoystick;
}

namespace leash::runtime {

class RuntimeJoystick final : public hal::Joystick {
 public:
  /// `backend_joystick` is used for source can; it and `clock` must outlive this.
  RuntimeJoystick(const JoystickConfig& config, const hal::Clock& clock, hal::Joystick& backend_joystick);
  ~RuntimeJoystick() override;
  RuntimeJoystick(const RuntimeJoystick&) = delete;
  RuntimeJoystick& operator=(const RuntimeJoystick&) = delete;

  /// Opens the gamepad, or checks remote teaching's credentials (the robot's). Empty on success, else
  /// "joystick DEVICE: why" or "joystick remote: why" (a missing credential file is named).
  std::string open();
  /// Remote teaching: reads commands from `channel` (the DDS process's, TelemetryBridge::remote_joy()) from now
  /// on; it must outlive this. Not for the other sources.
  void attach_remote(telemetry::RemoteJoyChannel& channel);
  Sample<JoystickState> read() noexcept override;

  /// key=value lines for the exit report: remote teaching's counters and matched writers; empty otherwise.
  std::string report() const;

 private:
  JoystickConfig config_;
  const hal::Clock& clock_;
  hal::Joystick& backend_;
  std::unique_ptr<hal::EvdevGamepad> evdev_;
  std::unique_ptr<telemetry::RemoteJoystick> remote_;
};

}  // namespace leash::runtime
