#include "host/runtime/in_memory_devices.hpp"

#include <cstdio>

namespace leash::runtime {

InMemoryDevices::InMemoryDevices(const RuntimeConfig& config, hal::Clock& clock)
    : compass_(clock, 1.0F),
      pan_servo_(clock, PanServoState{}),
      ultrasonic_(clock, 2.0F),
      gripper_(clock, GripperState{.width_m = config.controller.gripper.open_width_m, .holding = false}),
      wheels_(clock, WheelState{}),
      joystick_(clock, JoystickState{}),
      teacher_joystick_(config.joystick, clock, joystick_),
      camera_(config.camera, clock),
      io_{.clock = clock,
          .compass = compass_,
          .pan_servo = pan_servo_,
          .ultrasonic = ultrasonic_,
          .gripper = gripper_,
          .wheels = wheels_,
          .joystick = teacher_joystick_.joystick(),
          .camera = camera_},
      readings_(config.controller.safety.camera_timeout_s) {}

std::string InMemoryDevices::configure() {
  if (std::string problem = teacher_joystick_.open(); !problem.empty()) return problem;
  return camera_.open(pan_servo_);
}

std::vector<ProbeReading> InMemoryDevices::probe(double /*now_s*/) {
  return readings_.record(io_.read_snapshot(), camera_.problem());
}

std::string InMemoryDevices::report() const {
  char text[160];
  std::snprintf(text, sizeof text, "wheels_idle=%d\nwheels_left_radps=%.3f\nwheels_right_radps=%.3f\nwheels_stops=%llu\n",
                wheels_.idle() ? 1 : 0, static_cast<double>(wheels_.state().velocity_radps[0]),
                static_cast<double>(wheels_.state().velocity_radps[1]),
                static_cast<unsigned long long>(wheels_.stops()));
  return camera_.report() + text;
}

}  // namespace leash::runtime
