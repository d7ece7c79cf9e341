#pragma once
// The robot's heading sensor.

#include "firmware/io/sample.hpp"

namespace leash::hal {

/// Robot heading in the compass frame: radians in [0, 2 pi), counter-clockwise positive, 0 along the compass's
/// reference ("north"; in the simulator, the world's +x axis).
///
/// Status of a sample:
///   stale         no heading within the driver's timeout, or none yet since start-up
///   out_of_range  the heading is not finite (magnetometer saturated or not calibrated)
///   fault         the sensor reports an error
/// A sample that is not ok keeps the last value and its stamp, so its age stays known.
class Compass {
 public:
  virtual ~Compass() = default;

  /// The latest heading. Never throws and never waits for the sensor: the control loop is real-time.
  virtual Sample<float> read() noexcept = 0;
};

}  // namespace leash::hal
