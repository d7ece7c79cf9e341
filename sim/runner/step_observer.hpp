#pragma once
// Something that watches every control step of a scenario (leash_sil --telemetry publishes them over DDS).

#include "sim/runner/simulation.hpp"

namespace leash::sim {

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  /// Called after each control step, on the control thread: must not block.
  virtual void on_step(const Simulation& simulation) = 0;
};

}  // namespace leash::sim
