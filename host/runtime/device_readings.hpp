#pragma once
// Turns each device's Sample into a ProbeReading and remembers it: what both backends' probe() share.

#include <cstdio>
#include <string>
#include <vector>

#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"
#include "firmware/io/snapshot.hpp"
#include "host/runtime/robot_devices.hpp"

namespace leash::runtime {

class DeviceReadings {
 public:
  /// The camera counts as ok while its last frame is younger than this (the controller's camera_timeout_s).
  explicit DeviceReadings(double camera_timeout_s) : camera_timeout_s_(camera_timeout_s) {}

  /// Records the snapshot's seven devices (and the camera's problem text, if any); returns them all.
  std::vector<ProbeReading> record(const SensorSnapshot& snapshot, const std::string& camera_problem);
  /// Adds a device the snapshot does not carry (the IO node's heartbeat).
  void record_extra(const std::string& device, SampleStatus status, const std::string& value, double age_s);

 private:
  ProbeReading& slot(const std::string& device);
  template <class Value>
  void update(const std::string& device, const Sample<Value>& sample, double now_s, const std::string& value);

  double camera_timeout_s_;
  double camera_last_ok_s_ = -1.0;
  std::vector<ProbeReading> readings_;
};

}  // namespace leash::runtime
