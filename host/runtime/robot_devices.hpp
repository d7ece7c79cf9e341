#pragma once
// The robot's devices as the runtime brings them up, in the order of ros2_control's hardware lifecycle:
//
//   configure()   open what the config names (the CAN interface, the camera); a failure names the device
//   check_ready() every device's first sample ok within the timeout (driven by the runtime's bring-up loop)
//   activate()    arm the motors (closed-loop velocity, zero speed)
//
// and takes them down the other way: stop_motors() (zero velocity, then idle) before anything else at shutdown.
// Two backends: the CAN bus (CanRobot, the camera beside it) and in-memory devices for tests and benchmarks.

#include <memory>
#include <string>
#include <vector>

#include "firmware/io/sample.hpp"
#include "hal/clock.hpp"
#include "hal/robot_io.hpp"
#include "host/runtime/runtime_config.hpp"
#include "host/runtime/runtime_joystick.hpp"

namespace leash::runtime {

/// One device's latest reading, for the bring-up check and the `check` table.
struct ProbeReading {
  std::string device;
  SampleStatus status = SampleStatus::stale;
  bool ever_ok = false;    ///< an ok sample was seen since configure()
  std::string value;       ///< the last value, as text ("1.571 rad"); "-" before any
  double age_s = -1.0;     ///< since the last sample's stamp; < 0 before any
  std::string problem;     ///< extra reason where the device gives one (the camera's)
};

class RobotDevices {
 public:
  virtual ~RobotDevices() = default;

  /// Empty on success, else "<device>: <reason>".
  virtual std::string configure() = 0;
  /// Between steps and during bring-up: receive what the devices sent, send what was queued.
  virtual void poll(double now_s) noexcept = 0;
  /// Reads every device once and records each reading (for probes()).
  virtual std::vector<ProbeReading> probe(double now_s) = 0;
  virtual void activate() noexcept = 0;
  /// Zero velocity to both wheels, then idle, through the loop's own drivers (the loop thread only).
  virtual void stop_motors() noexcept = 0;
  /// The same stop, from any thread and at once: the watchdog's, when the loop has stalled and will not poll the
  /// bus (hal/can/drivers/odrive_emergency_stop.hpp).
  virtual void emergency_stop() noexcept = 0;
  virtual bool motor_error() const noexcept = 0;
  /// Tries to get queued commands onto the wire, at most timeout_s.
  virtual void flush(double timeout_s) noexcept = 0;
  virtual hal::RobotIo& io() noexcept = 0;
  /// The joystick io() reads, to attach remote teaching's channel once the DDS process runs.
  virtual RuntimeJoystick& teacher_joystick() noexcept = 0;
  /// key=value lines of the backend's counters, for the exit report.
  virtual std::string report() const = 0;
};

/// The devices the config names, not yet configured. `clock` must outlive them.
std::unique_ptr<RobotDevices> make_robot_devices(const RuntimeConfig& config, hal::Clock& clock);

/// Probes until every device has given an ok sample or timeout_s passes; empty when all did, else one line per
/// device that did not ("compass: stale, no ok sample within 3 s").
std::string check_ready(RobotDevices& devices, const hal::Clock& clock, double timeout_s);

/// The status table of `check`: device, status, last value, age.
std::string format_probe_table(const std::vector<ProbeReading>& readings);

}  // namespace leash::runtime
