#include "host/tools/telemetry/teach.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "hal/linux/evdev_gamepad.hpp"
#include "hal/linux/monotonic_clock.hpp"
#include "hal/linux/realtime_clock.hpp"
#include "host/telemetry/dds_security.hpp"
#include "host/telemetry/remote_joy_reader.hpp"
#include "host/telemetry/remote_joy_writer.hpp"
#include "host/telemetry/remote_joystick.hpp"

#include <nlohmann/json.hpp>

namespace leash::telemetry {

namespace {

/// `value` to 1/`per_unit`: what a person reading the line needs, without float noise (0.1F is 0.100000001).
double rounded(double value, double per_unit) { return std::round(value * per_unit) / per_unit; }

}  // namespace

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
  ParticipantParameters participant = options.dds;
  participant.security = credentials_in(options.credentials_dir, options.identity);
  // The robot's two halves in one process: the DDS reader and the control thread's joystick, over one channel.
  RemoteJoyChannel channel;
  const RemoteJoyReader reader(participant, channel);
  RemoteJoystick joystick(channel, clock);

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
      nlohmann::json axes = nlohmann::json::array();
      for (const float axis : sample.value.axes) axes.push_back(rounded(axis, 1e4));
      // The age of the last accepted command; none before the first (connected is set by acceptance only).
      const nlohmann::json age_ms =
          sample.value.connected ? nlohmann::json(rounded((clock.now_s() - sample.stamp_s) * 1e3, 10.0)) : nullptr;
      const nlohmann::json line{{"status", to_string(sample.status)}, {"axes", axes},
                                {"buttons", sample.value.buttons}, {"age_ms", age_ms}};
      std::printf("%s\n", line.dump().c_str());
      std::fflush(stdout);
      previous = sample;
      printed = true;
    }
    next += period;
    if (next < Clock::now()) next = Clock::now();
    std::this_thread::sleep_until(next);
  }
  const RemoteJoystickCounters counters = joystick.counters();
  const nlohmann::json totals{{"received", counters.received}, {"refused_out_of_range", counters.refused_out_of_range},
                              {"accepted", counters.accepted}, {"ignored_stale", counters.ignored_stale}};
  std::printf("%s\n", totals.dump().c_str());
  return 0;
}

}  // namespace leash::telemetry
