#include "host/tools/telemetry/teach.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "hal/linux/evdev_gamepad.hpp"
#include "hal/linux/monotonic_clock.hpp"
#include "hal/linux/realtime_clock.hpp"
#include "host/telemetry/dds_security.hpp"
#include "host/telemetry/remote_joy_writer.hpp"
#include "host/telemetry/remote_joystick.hpp"

namespace leash::telemetry {

int teach(const TeachOptions& options, const std::function<bool()>& stop) {
  const hal::MonotonicClock clock;
  hal::EvdevParameters pad_parameters;
  pad_parameters.accept_streams = true;  // a FIFO of input_events (tests, a recording) as well as a pad
  hal::EvdevGamepad pad(options.device, clock, pad_parameters);
  if (const std::string problem = pad.open(); !problem.empty()) throw std::runtime_error(problem);
  if (!pad.is_evdev_device()) {
    std::fprintf(stderr, "leash_telemetry teach: %s is not an evdev device; axes use the 16-bit range\n",
                 options.device.c_str());
  }
  ParticipantParameters participant = options.dds;
  participant.security = credentials_in(options.credentials_dir, options.identity);
  RemoteJoyWriter writer(participant);

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / options.rate_hz));
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeout_s));
  auto next = start;
  bool matched = false;
  std::uint64_t sent = 0;
  std::uint64_t write_errors = 0;
  int code = 0;
  while (!stop()) {
    const Sample<JoystickState> sample = pad.read();
    if (sample.status != SampleStatus::ok || !sample.value.connected) {
      std::fprintf(stderr, "leash_telemetry teach: the gamepad %s; no more commands (the robot stops turning by itself)\n",
                   sample.status != SampleStatus::ok ? "failed" : "was unplugged");
      code = 1;
      break;
    }
    if (writer.write(sample.value, hal::realtime_now_s())) {
      ++sent;
    } else {
      ++write_errors;
    }
    if (!matched && writer.matched_readers() > 0) {
      matched = true;
      std::fprintf(stderr, "leash_telemetry teach: the robot's reader matched after %.3f s\n",
                   std::chrono::duration<double>(Clock::now() - start).count());
      if (options.ready) std::cout << "{\"ready\":true}" << std::endl;
    }
    if (options.timeout_s > 0.0 && Clock::now() >= deadline) break;
    next += period;
    if (next < Clock::now()) next = Clock::now();  // late (descheduled): no burst to catch up
    std::this_thread::sleep_until(next);
  }
  std::fprintf(stderr, "leash_telemetry teach: %llu commands sent, %llu write errors, %llu gamepad events\n",
               static_cast<unsigned long long>(sent), static_cast<unsigned long long>(write_errors),
               static_cast<unsigned long long>(pad.counters().events));
  return code;
}

int listen(const ListenOptions& options, const std::function<bool()>& stop) {
  const hal::MonotonicClock clock;
  RemoteJoystickParameters parameters;
  parameters.participant = options.dds;
  parameters.participant.security = credentials_in(options.credentials_dir, options.identity);
  RemoteJoystick joystick(parameters, clock);

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / options.rate_hz));
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeout_s));
  auto next = start;
  bool printed = false;
  Sample<JoystickState> previous;
  while (!stop() && (options.timeout_s <= 0.0 || Clock::now() < deadline)) {
    const Sample<JoystickState> sample = joystick.read();
    const bool changed = !printed || sample.status != previous.status || sample.value.axes != previous.value.axes ||
                         sample.value.buttons != previous.value.buttons;
    if (changed) {
      const auto& axes = sample.value.axes;
      // The age of the last accepted command; none before the first (connected is set by acceptance only).
      char age_ms[32] = "null";
      if (sample.value.connected) std::snprintf(age_ms, sizeof age_ms, "%.1f", (clock.now_s() - sample.stamp_s) * 1e3);
      std::printf("{\"status\":\"%s\",\"axes\":[%.4f,%.4f,%.4f,%.4f],\"buttons\":%u,\"age_ms\":%s}\n",
                  to_string(sample.status), static_cast<double>(axes[0]), static_cast<double>(axes[1]),
                  static_cast<double>(axes[2]), static_cast<double>(axes[3]), sample.value.buttons, age_ms);
      std::fflush(stdout);
      previous = sample;
      printed = true;
    }
    next += period;
    if (next < Clock::now()) next = Clock::now();
    std::this_thread::sleep_until(next);
  }
  const RemoteJoystickCounters counters = joystick.counters();
  std::printf("{\"received\":%llu,\"refused_out_of_range\":%llu,\"accepted\":%llu,\"ignored_stale\":%llu}\n",
              static_cast<unsigned long long>(counters.received),
              static_cast<unsigned long long>(counters.refused_out_of_range),
              static_cast<unsigned long long>(counters.accepted), static_cast<unsigned long long>(counters.ignored_stale));
  return 0;
}

}  // namespace leash::telemetry
