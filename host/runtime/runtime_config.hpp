#pragma once
// The onboard runtime's configuration (docs/runtime.md has every key with its default): read from one YAML file,
// strictly (host/config/yaml_fields.hpp). Any problem, a missing required key, a wrong type, an unknown key or a
// value out of range, refuses the whole file with "FILE:LINE: KEY: reason", so the robot never starts half
// configured.

#include <cstdint>
#include <string>

#include "firmware/control/controller.hpp"
#include "hal/can/codec/node_ids.hpp"
#include "hal/linux/evdev_gamepad.hpp"
#include "host/runtime/log/log_level.hpp"

namespace leash::runtime {

/// Where the devices are: the CAN bus, or in-memory devices that answer ok and never move (for the tests and the
/// jitter benchmark on a machine without CAN).
enum class DeviceBackend : std::uint8_t { can, in_memory };
/// The camera: a V4L2 webcam, the frame file leash_sim_bridge writes (hal/linux/shared_frame.hpp), or a synthetic
/// still picture at 15 Hz (tests and benchmarks, with the in-memory devices).
enum class CameraSource : std::uint8_t { v4l2, shared_frame, synthetic };

struct CameraConfig {
  CameraSource source = CameraSource::v4l2;
  std::string device = "/dev/video0";               ///< v4l2
  std::string frame_file = "/dev/shm/leash-camera";  ///< shared_frame
};

/// The teacher's joystick: the IO node's (on CAN), a host gamepad through evdev (hal/linux/evdev_gamepad.hpp), or
/// remote teaching over DDS Security (host/telemetry/remote_joystick.hpp, docs/telemetry.md "Remote teaching").
enum class JoystickSource : std::uint8_t { can, evdev, remote };

/// Remote teaching's participant: its own domain (never telemetry's: one process holds one participant per
/// domain), the robot's credentials.
struct RemoteTeachingConfig {
  std::string credentials_dir;  ///< what make-credentials.sh made; the robot's files are used
  std::uint32_t domain_id = 0;  ///< 0..230 (the governance's domains), not telemetry.domain_id when it is enabled
  std::string cyclone_config;   ///< empty: Cyclone's default (or $CYCLONEDDS_URI)
};

struct JoystickConfig {
  JoystickSource source = JoystickSource::can;
  std::string device;  ///< evdev: /dev/input/eventN or /dev/input/by-id/...-event-joystick
  /// evdev: the decoder's mapping (the config sets the turn axis and buttons 0-2), how often an unplugged pad is
  /// looked for; a real input device only (accept_streams stays false).
  hal::EvdevParameters evdev;
  RemoteTeachingConfig remote;
};

struct ControlConfig {
  double rate_hz = 20.0;            ///< the controller's period is 1 / rate_hz
  int realtime_priority = 50;       ///< SCHED_FIFO priority of the control thread; 0: do not ask for it
  bool lock_memory = true;          ///< mlockall(MCL_CURRENT | MCL_FUTURE)
  double check_timeout_s = 3.0;     ///< every device's first sample must be ok within this
  /// A loop this late is stalled: the watchdog stops the motors and the supervisor latches (SafetySupervisor).
  double stall_after_s = 0.15;
  /// Sensors (and a lost joystick) good again this long before the supervisor lets the robot drive.
  double recover_after_s = 0.5;
  /// Teaching session: the teacher's joystick is required, and losing it stops the robot (SafetySupervisor).
  bool teaching = false;
};

struct MemoryConfig {
  std::string file = "/var/lib/leash/memory.leash";
  double autosave_period_s = 60.0;
};

struct TelemetryConfig {
  bool enabled = false;
  std::uint32_t domain_id = 0;
  std::string cyclone_config;  ///< empty: Cyclone's default (or $CYCLONEDDS_URI)
};

/// The runtime's log (host/runtime/log/logger.hpp): lines less severe than `level` are not written.
struct LogConfig {
  LogLevel level = LogLevel::info;
};

struct RuntimeConfig {
  std::string path;  ///< the file it was read from, for messages
  DeviceBackend devices = DeviceBackend::can;
  std::string can_interface = "can0";
  hal::can::CanNodeIds node_ids;
  CameraConfig camera;
  JoystickConfig joystick;
  ControlConfig control;
  /// The parameters a user tunes (the controller's own defaults otherwise); see parse_config for the keys.
  ControllerParameters controller;
  MemoryConfig memory;
  TelemetryConfig telemetry;
  LogConfig log;
};

struct ConfigLoad {
  RuntimeConfig config;
  std::string error;  ///< empty on success, else "FILE:LINE: KEY: reason"
  bool ok() const { return error.empty(); }
};

/// Parses `yaml_text` as read from `path` (named in errors).
ConfigLoad parse_config(const std::string& yaml_text, const std::string& path);
/// Reads and parses the file; a missing or unreadable file is an error naming it.
ConfigLoad load_config(const std::string& path);

const char* to_string(DeviceBackend backend);
const char* to_string(CameraSource source);
const char* to_string(JoystickSource source);

}  // namespace leash::runtime
