#pragma once
// leash_telemetry teach: remote teaching from the host (docs/telemetry.md, "Remote teaching"). Reads an evdev
// gamepad and publishes its state as sensor_msgs/Joy on rt/leash/remote_joy at a fixed rate, each command
// stamped on the wall clock when it is sent, over a DDS Security participant with the teacher's credentials.
// leash_telemetry teach-listen: the robot's end without the robot, to try it out: a RemoteJoyReader and the
// RemoteJoystick over its channel, in this one process, read at a fixed rate, printed.

#include <functional>
#include <string>

#include "host/telemetry/dds_participant.hpp"

namespace leash::telemetry {

struct TeachOptions {
  ParticipantParameters dds;     ///< domain and config; security is filled from credentials_dir
  std::string device;            ///< /dev/input/eventN (or a pipe of struct input_event)
  std::string credentials_dir;   ///< what host/telemetry/security/make-credentials.sh made
  std::string identity = "teacher";
  double rate_hz = 20.0;
  double timeout_s = 0.0;        ///< 0: until stopped
  bool ready = false;            ///< print {"ready":true} once the robot's reader matched (after the handshake)
};

/// Runs until `stop()` is true, the timeout, or the pad is unplugged. Exit code: 0 done, 1 the pad was unplugged
/// or failed (the robot then stops turning by itself within its age limit). Throws std::runtime_error when the
/// device cannot be opened or DDS cannot be set up (a missing credential file is named).
int teach(const TeachOptions& options, const std::function<bool()>& stop);

struct ListenOptions {
  ParticipantParameters dds;     ///< domain and config; security is filled from credentials_dir
  std::string credentials_dir;
  std::string identity = "robot";
  double rate_hz = 20.0;         ///< how often the joystick is read, as the control loop would
  double timeout_s = 0.0;        ///< 0: until stopped
};

/// Reads a RemoteJoystick until `stop()` or the timeout and prints a JSON line whenever its status, axes or
/// buttons change ({"status":"ok","axes":[...],"buttons":N,"age_ms":A}, A the last accepted command's age, null
/// before the first), then its counters ({"received":N,...}). Exit code 0.
/// Throws std::runtime_error like teach().
int listen(const ListenOptions& options, const std::function<bool()>& stop);

}  // namespace leash::telemetry
