#pragma once
// The gripper that carries objects between the task's places.

#include "firmware/io/command.hpp"
#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"

namespace leash::hal {

/// Widths are metres between the jaws.
///
/// Status of a sample (value: GripperState, the opening and whether the jaws stopped on an object):
///   stale         no width report within the driver's timeout, or none yet since start-up
///   out_of_range  the reported width is negative, wider than the jaws open or not finite
///   fault         the gripper reports an error (jammed, motor overload)
/// A sample that is not ok keeps the last value and its stamp, so its age stays known.
class Gripper {
 public:
  virtual ~Gripper() = default;

  /// Opens or closes toward command.width_m; hold_current leaves the jaws as they are. Never throws: a command the
  /// driver cannot deliver is dropped and counted by the driver, and the next read() shows the real width.
  virtual void command(const GripperCommand& command) noexcept = 0;

  /// The latest width. Never throws and never waits for the gripper: the control loop is real-time.
  virtual Sample<GripperState> read() noexcept = 0;
};

}  // namespace leash::hal
