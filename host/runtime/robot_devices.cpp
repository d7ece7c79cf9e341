#include "host/runtime/robot_devices.hpp"

#include <time.h>

#include <cstdio>

#include "host/runtime/can_devices.hpp"
#include "host/runtime/in_memory_devices.hpp"

namespace leash::runtime {

std::unique_ptr<RobotDevices> make_robot_devices(const RuntimeConfig& config, hal::Clock& clock) {
  if (config.devices == DeviceBackend::in_memory) return std::make_unique<InMemoryDevices>(config, clock);
  return std::make_unique<CanDevices>(config, clock);
}

std::string check_ready(RobotDevices& devices, const hal::Clock& clock, double timeout_s) {
  const double until_s = clock.now_s() + timeout_s;
  std::vector<ProbeReading> readings;
  while (true) {
    const double now_s = clock.now_s();
    devices.poll(now_s);
    readings = devices.probe(now_s);
    bool all_ok = true;
    for (const ProbeReading& reading : readings) all_ok = all_ok && reading.ever_ok && reading.status == SampleStatus::ok;
    if (all_ok) return {};
    if (now_s >= until_s) break;
    const timespec pause{0, 10'000'000};
    nanosleep(&pause, nullptr);
  }
  char within[32];
  std::snprintf(within, sizeof within, "%g s", timeout_s);
  std::string failures;
  for (const ProbeReading& reading : readings) {
    if (reading.ever_ok && reading.status == SampleStatus::ok) continue;
    failures += (failures.empty() ? "" : "\n") + reading.device + ": " + to_string(reading.status) +
                (reading.ever_ok ? ", not ok at the end of the check" : ", no ok sample within " + std::string(within));
    if (!reading.problem.empty()) failures += " (" + reading.problem + ")";
  }
  return failures;
}

std::string format_probe_table(const std::vector<ProbeReading>& readings) {
  std::string table;
  char line[256];
  std::snprintf(line, sizeof line, "%-12s %-13s %-22s %s\n", "device", "status", "last value", "age");
  table += line;
  for (const ProbeReading& reading : readings) {
    char age[32] = "-";
    if (reading.age_s >= 0.0) std::snprintf(age, sizeof age, "%.3f s", reading.age_s);
    std::snprintf(line, sizeof line, "%-12s %-13s %-22s %s%s%s\n", reading.device.c_str(), to_string(reading.status),
                  reading.value.c_str(), age, reading.problem.empty() ? "" : "  ", reading.problem.c_str());
    table += line;
  }
  return table;
}

}  // namespace leash::runtime
