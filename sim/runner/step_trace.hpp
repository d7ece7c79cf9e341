#pragma once
// A CSV line per control step of what the teacher and the controller did: for finding out why a robot turned
// where it did (`leash_sil --trace FILE`). Ground truth and model state side by side; one header line first.

#include <cstdint>
#include <ostream>

#include "firmware/control/navigator.hpp"
#include "firmware/io/command.hpp"
#include "sim/geometry/pose.hpp"

namespace leash::sim {

struct TraceTeacher {
  int round = 0;
  float desired_heading_rad = 0.0F;
  float turn_axis = 0.0F;
};

class StepTrace {
 public:
  /// Writes the header line.
  explicit StepTrace(std::ostream& out);

  /// A step that ended in a safety stop leaves `state` as the last step that ran the navigator. `collisions`: the
  /// times the body has met a wall or a block since the start (ground truth).
  void write(const Pose2D& pose, const TraceTeacher& teacher, const ControllerCommand& command,
             const NavigatorState& state, std::uint32_t collisions);

 private:
  std::ostream& out_;
};

}  // namespace leash::sim
