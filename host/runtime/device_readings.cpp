#include "host/runtime/device_readings.hpp"

#include <algorithm>

namespace leash::runtime {
namespace {

std::string format(const char* pattern, double a, double b = 0.0) {
  char text[96];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

}  // namespace

ProbeReading& DeviceReadings::slot(const std::string& device) {
  const auto found = std::find_if(readings_.begin(), readings_.end(),
                                  [&device](const ProbeReading& reading) { return reading.device == device; });
  if (found != readings_.end()) return *found;
  ProbeReading reading;
  reading.device = device;
  reading.value = "-";
  readings_.push_back(reading);
  return readings_.back();
}

template <class Value>
void DeviceReadings::update(const std::string& device, const Sample<Value>& sample, double now_s,
                            const std::string& value) {
  ProbeReading& reading = slot(device);
  reading.status = sample.status;
  if (sample.ok()) reading.ever_ok = true;
  // A sample that is not ok keeps the last value and stamp (hal/ rule); before any, there is none to show.
  if (reading.ever_ok || sample.stamp_s > 0.0) {
    reading.value = value;
    reading.age_s = now_s - sample.stamp_s;
  } else {
    reading.value = "-";
    reading.age_s = -1.0;
  }
}

std::vector<ProbeReading> DeviceReadings::record(const SensorSnapshot& snapshot, const std::string& camera_problem) {
  const double now_s = snapshot.time_s;
  update("compass", snapshot.compass_heading_rad, now_s, format("%.3f rad", snapshot.compass_heading_rad.value));
  update("pan_servo", snapshot.pan_servo, now_s,
         format("%.3f rad", snapshot.pan_servo.value.angle_rad) + (snapshot.pan_servo.value.moving ? " moving" : ""));
  update("ultrasonic", snapshot.ultrasonic_range_m, now_s, format("%.3f m", snapshot.ultrasonic_range_m.value));
  update("gripper", snapshot.gripper, now_s,
         format("%.3f m", snapshot.gripper.value.width_m) + (snapshot.gripper.value.holding ? " holding" : ""));
  const WheelState& wheels = snapshot.wheels.value;
  update("wheels", snapshot.wheels, now_s, format("%.2f %.2f rad/s", wheels.velocity_radps[0], wheels.velocity_radps[1]));
  const JoystickState& joystick = snapshot.joystick.value;
  update("joystick", snapshot.joystick, now_s,
         joystick.connected ? format("turn %.2f", joystick.axes[JoystickState::kTurnAxis]) : std::string("unplugged"));

  // The camera is ok once per frame and stale between frames: it counts as ok while frames keep coming.
  if (snapshot.camera.ok()) camera_last_ok_s_ = snapshot.camera.stamp_s;
  Sample<CameraFrame> camera = snapshot.camera;
  if (camera.status == SampleStatus::stale && camera_last_ok_s_ >= 0.0 &&
      now_s - camera_last_ok_s_ <= camera_timeout_s_) {
    camera.status = SampleStatus::ok;
  }
  update("camera", camera, now_s, format("pan %.3f rad", snapshot.camera.value.pan_angle_rad));
  slot("camera").problem = camera_problem;
  return readings_;
}

void DeviceReadings::record_extra(const std::string& device, SampleStatus status, const std::string& value,
                                  double age_s) {
  ProbeReading& reading = slot(device);
  reading.status = status;
  if (status == SampleStatus::ok) reading.ever_ok = true;
  reading.value = value;
  reading.age_s = age_s;
}

}  // namespace leash::runtime
