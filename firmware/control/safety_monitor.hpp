#pragma once
// Refuses to move on untrustworthy input: a required sensor that is stale, faulted, out of range, not finite or
// too old stops the wheels, and the command says which sensor and why. Nothing is learned while stopped.
//
// One exception: a range sensor that reads out of range (hal/ultrasonic.hpp: closer than its minimum range, or a
// value that is negative or not a number) is taken as "blocked ahead", not as a stop. Stopping the wheels there
// would be a trap: a robot pressed against a block could then never turn away from it, neither by itself nor on
// the teacher's joystick. Blocked ahead, it does not drive forward but may still turn.

#include <cmath>
#include <cstdint>

#include "firmware/io/command.hpp"
#include "firmware/io/snapshot.hpp"

namespace leash {

struct SafetyParameters {
  float max_sample_age_s = 0.25F;    ///< compass, ultrasonic, wheels, pan servo: five control periods at 20 Hz
  float camera_timeout_s = 1.0F;     ///< no camera frame for this long stops the robot: it would navigate blind
};

struct SafetyVerdict {
  SafetyStop stop = SafetyStop::none;
  SampleStatus status = SampleStatus::ok;
  bool blocked_ahead = false;  ///< the range sensor reads too close to measure: no forward motion
};

class SafetyMonitor {
 public:
  explicit SafetyMonitor(const SafetyParameters& parameters = {}) : parameters_(parameters) {}

  SafetyVerdict check(const SensorSnapshot& snapshot) {
    if (!started_) {
      started_ = true;
      last_frame_s_ = snapshot.time_s;
    }
    if (snapshot.camera.ok() && snapshot.camera.value.image != nullptr) last_frame_s_ = snapshot.time_s;

    const SampleStatus compass = judge(snapshot.compass_heading_rad, snapshot.time_s, std::isfinite(snapshot.compass_heading_rad.value));
    if (compass != SampleStatus::ok) return {SafetyStop::compass, compass};
    const float range_m = snapshot.ultrasonic_range_m.value;
    const SampleStatus ultrasonic = judge(snapshot.ultrasonic_range_m, snapshot.time_s, std::isfinite(range_m) && range_m >= 0.0F);
    const bool blocked_ahead = ultrasonic == SampleStatus::out_of_range;
    if (ultrasonic != SampleStatus::ok && !blocked_ahead) return {SafetyStop::ultrasonic, ultrasonic};
    const WheelState& wheels = snapshot.wheels.value;
    const bool wheels_finite = std::isfinite(wheels.position_rad[0]) && std::isfinite(wheels.position_rad[1]) &&
                               std::isfinite(wheels.velocity_radps[0]) && std::isfinite(wheels.velocity_radps[1]);
    const SampleStatus wheel_status = judge(snapshot.wheels, snapshot.time_s, wheels_finite);
    if (wheel_status != SampleStatus::ok) return {SafetyStop::wheels, wheel_status};
    const SampleStatus pan = judge(snapshot.pan_servo, snapshot.time_s, std::isfinite(snapshot.pan_servo.value.angle_rad));
    if (pan != SampleStatus::ok) return {SafetyStop::pan_servo, pan};
    if (snapshot.time_s - last_frame_s_ > parameters_.camera_timeout_s) return {SafetyStop::camera, SampleStatus::stale};
    return {SafetyStop::none, SampleStatus::ok, blocked_ahead};
  }

 private:
  template <typename Value>
  SampleStatus judge(const Sample<Value>& sample, double now_s, bool value_valid) const {
    if (sample.status != SampleStatus::ok) return sample.status;
    if (!value_valid) return SampleStatus::out_of_range;
    if (now_s - sample.stamp_s > parameters_.max_sample_age_s) return SampleStatus::stale;
    return SampleStatus::ok;
  }

  SafetyParameters parameters_;
  bool started_ = false;
  double last_frame_s_ = 0.0;
};

}  // namespace leash
