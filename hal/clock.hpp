#pragma once
// The time base of the control loop.

namespace leash::hal {

/// Monotonic time in seconds: the onboard runtime's CLOCK_MONOTONIC, or the simulator's physics time in lockstep.
/// Every device stamps its samples (Sample::stamp_s) on this same clock, so snapshot.time_s - stamp_s is a
/// sample's age. now_s() never throws and never goes backwards.
class Clock {
 public:
  virtual ~Clock() = default;

  virtual double now_s() const noexcept = 0;
};

}  // namespace leash::hal
