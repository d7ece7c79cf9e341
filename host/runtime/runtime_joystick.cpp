#include "host/runtime/runtime_joystick.hpp"

#include <cstdio>
#include <exception>

#include "host/telemetry/dds_security.hpp"
#include "host/telemetry/remote_joystick.hpp"

namespace leash::runtime {

RuntimeJoystick::RuntimeJoystick(const JoystickConfig& config, const hal::Clock& clock, hal::Joystick& backend_joystick)
    : config_(config), clock_(clock), backend_(backend_joystick) {
  if (config.source == JoystickSource::evdev) evdev_ = std::make_unique<hal::EvdevGamepad>(config.device, clock, config.evdev);
}

RuntimeJoystick::~RuntimeJoystick() = default;

std::string RuntimeJoystick::open() {
  if (evdev_) return evdev_->open();
  if (config_.source != JoystickSource::remote) return {};
  try {
    telemetry::require_readable(telemetry::credentials_in(config_.remote.credentials_dir, "robot"));
  } catch (const std::exception& error) {
    return std::string("joystick remote: ") + error.what();
  }
  return {};
}

void RuntimeJoystick::attach_remote(telemetry::RemoteJoyChannel& channel) {
  remote_ = std::make_unique<telemetry::RemoteJoystick>(channel, clock_);
}

Sample<JoystickState> RuntimeJoystick::read() noexcept {
  if (evdev_) return evdev_->read();
  if (config_.source != JoystickSource::remote) return backend_.read();
  const Sample<JoystickState> sample = remote_ ? remote_->read() : Sample<JoystickState>{};
  if (sample.status != SampleStatus::stale) return sample;
  return {JoystickState{}, clock_.now_s(), SampleStatus::ok};
}

std::string RuntimeJoystick::report() const {
  if (!remote_) return {};
  const telemetry::RemoteJoystickCounters counters = remote_->counters();
  char text[256];
  std::snprintf(text, sizeof text,
                "remote_matched_writers=%u\nremote_received=%llu\nremote_refused_out_of_range=%llu\n"
                "remote_accepted=%llu\nremote_ignored_stale=%llu\n",
                remote_->matched_writers(), static_cast<unsigned long long>(counters.received),
                static_cast<unsigned long long>(counters.refused_out_of_range),
                static_cast<unsigned long long>(counters.accepted),
                static_cast<unsigned long long>(counters.ignored_stale));
  return text;
}

}  // namespace leash::runtime
