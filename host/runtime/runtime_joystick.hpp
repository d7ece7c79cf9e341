#pragma once
// The teacher's joystick the config names, as the one hal::Joystick the RobotIo reads: the backend's own (the IO
// node's on CAN, the unplugged in-memory one), a host gamepad through evdev, or remote teaching over DDS Security
// (docs/telemetry.md, "Remote teaching"), which then replace it.
//
// Remote teaching with no fresh command (none yet, or the last one older than its age limit) reads as a pad put
// down: ok, connected = false, neutral, stamped now (hal/joystick.hpp: the teacher letting go is no error), so the
// robot starts and runs before a teacher joins; the controller and the supervisor act on ok and connected only,
// so this is the same for them as stale. A refused command still reads out_of_range.

#include <functional>
#include <memory>
#include <string>

#include "hal/clock.hpp"
#include "hal/joystick.hpp"
#include "hal/linux/evdev_gamepad.hpp"
#include "host/runtime/runtime_config.hpp"
#include "host/telemetry/remote_command.hpp"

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

  /// Opens the gamepad, or joins remote teaching's domain with the robot's credentials. Empty on success, else
  /// "joystick DEVICE: why" or "joystick remote: why" (a missing credential file is named).
  std::string open();
  /// Before open(), remote teaching reads as no teacher (ok, connected = false).
  Sample<JoystickState> read() noexcept override;

  /// Remote teaching's counters, for telemetry_stats; empty for the other sources.
  std::function<telemetry::RemoteJoystickCounters()> remote_counters() const;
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
