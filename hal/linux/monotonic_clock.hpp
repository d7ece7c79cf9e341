#pragma once
// hal::Clock on Linux's CLOCK_MONOTONIC: the onboard runtime's time base, shared by the CAN transport's poll() and
// the drivers' read(), so a sample's age is snapshot.time_s - stamp_s.

#include <time.h>

#include "hal/clock.hpp"

namespace leash::hal {

class MonotonicClock final : public Clock {
 public:
  double now_s() const noexcept override {
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
  }
};

}  // namespace leash::hal
