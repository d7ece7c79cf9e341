#pragma once
// Wall-clock time (CLOCK_REALTIME), for stamps that cross machines: a remote-teaching command is stamped by the
// teaching host and judged by the robot (host/telemetry/remote_joystick.hpp), which only works on clocks kept in
// step (NTP or PTP). Not a hal::Clock: the wall clock may jump, and the control loop's clock must not.

#include <time.h>

namespace leash::hal {

inline double realtime_now_s() noexcept {
  timespec now{};
  clock_gettime(CLOCK_REALTIME, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

}  // namespace leash::hal
