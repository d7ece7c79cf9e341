#pragma once
// The simulator's time base: physics time, advanced by the lockstep runner after each physics step, so every sample
// the simulated devices stamp lies on the clock the controller's snapshot uses.

#include <algorithm>

#include "hal/clock.hpp"

namespace leash::sim {

class SimClock final : public hal::Clock {
 public:
  double now_s() const noexcept override { return now_s_; }

  /// Moves time on by dt_s; a negative step is ignored, so the clock never goes backwards (hal/clock.hpp).
  void advance(double dt_s) noexcept { now_s_ += std::max(dt_s, 0.0); }

 private:
  double now_s_ = 0.0;
};

}  // namespace leash::sim
