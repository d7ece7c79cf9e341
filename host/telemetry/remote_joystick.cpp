#include "host/telemetry/remote_joystick.hpp"

#include "hal/linux/realtime_clock.hpp"

namespace leash::telemetry {

RemoteJoystick::RemoteJoystick(RemoteJoyChannel& channel, const hal::Clock& control_clock,
                               const RemoteCommandLimits& limits)
    : channel_(channel), control_clock_(control_clock), gate_(limits) {}

Sample<JoystickState> RemoteJoystick::read() noexcept {
  const double now_wall_s = hal::realtime_now_s();
  RemoteCommand command;
  if (channel_.newest.take(command)) {
    switch (gate_.take(command, now_wall_s, control_clock_.now_s())) {
      case CommandVerdict::accepted: channel_.accepted.fetch_add(1, std::memory_order_relaxed); break;
      case CommandVerdict::stale: channel_.ignored_stale.fetch_add(1, std::memory_order_relaxed); break;
      case CommandVerdict::refused: break;  // counted on arrival
    }
  }
  Sample<JoystickState> sample = gate_.sample(now_wall_s);
  if (!channel_.reader_up.load(std::memory_order_acquire)) sample.status = SampleStatus::fault;
  return sample;
}

}  // namespace leash::telemetry
