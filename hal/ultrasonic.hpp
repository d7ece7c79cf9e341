#pragma once
// The range sensor that looks ahead along the robot's forward axis.

#include "firmware/io/sample.hpp"

namespace leash::hal {

/// Distance to the nearest echo ahead, in metres.
///
/// Status of a sample:
///   ok            also when nothing echoes within the sensor's maximum range: the value is then that maximum,
///                 because an empty path ahead is not an error and the controller stops on anything not ok
///   stale         no measurement within the driver's timeout, or none yet since start-up
///   out_of_range  closer than the sensor's minimum range, negative or not finite: too close to measure
///   fault         the sensor reports an error
/// A sample that is not ok keeps the last value and its stamp, so its age stays known.
class Ultrasonic {
 public:
  virtual ~Ultrasonic() = default;

  /// The latest range. Never throws and never waits for the sensor: the control loop is real-time.
  virtual Sample<float> read() noexcept = 0;
};

}  // namespace leash::hal
