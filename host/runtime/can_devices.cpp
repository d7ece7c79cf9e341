#include "host/runtime/can_devices.hpp"

#include <time.h>

namespace leash::runtime {

CanDevices::CanDevices(const RuntimeConfig& config, hal::Clock& clock)
    : interface_(config.can_interface),
      clock_(clock),
      camera_(config.camera, clock),
      robot_(bus_, clock, camera_, config.node_ids),
      joystick_(config.joystick, clock, robot_.joystick),
      io_{.clock = clock,
          .compass = robot_.compass,
          .pan_servo = robot_.pan_servo,
          .ultrasonic = robot_.ultrasonic,
          .gripper = robot_.gripper,
          .wheels = robot_.wheels,
          .joystick = joystick_.joystick(),
          .camera = camera_},
      readings_(config.controller.safety.camera_timeout_s) {}

std::string CanDevices::configure() {
  const hal::can::OpenResult opened = bus_.open(interface_.c_str());
  if (!opened.ok()) return "can " + interface_ + ": " + opened.message;
  if (std::string problem = joystick_.open(); !problem.empty()) return problem;
  return camera_.open(robot_.pan_servo);
}

std::vector<ProbeReading> CanDevices::probe(double now_s) {
  const SampleStatus node = robot_.heartbeat.status(now_s);
  readings_.record_extra("io_node", node, "uptime " + std::to_string(robot_.heartbeat.uptime_ms()) + " ms",
                         node == SampleStatus::stale ? -1.0 : 0.0);
  return readings_.record(io_.read_snapshot(), camera_.problem());
}

bool CanDevices::motor_error() const noexcept {
  return robot_.wheels.axis(WheelSide::left).axis_error() != 0 || robot_.wheels.axis(WheelSide::right).axis_error() != 0;
}

void CanDevices::flush(double timeout_s) noexcept {
  // The TX ring drains at each poll; a few polls 2 ms apart get a stop's frames out even on a busy bus.
  const double until_s = clock_.now_s() + timeout_s;
  while (clock_.now_s() < until_s) {
    bus_.poll(clock_.now_s());
    const timespec pause{0, 2'000'000};
    nanosleep(&pause, nullptr);
  }
}

std::string CanDevices::report() const {
  const hal::can::TransportCounters& bus = bus_.counters();
  return camera_.report() + "io_node_restarts=" + std::to_string(robot_.heartbeat.restarts()) +
         "\nbus_rx_frames=" + std::to_string(bus.rx.frames) + "\nbus_rx_decode_errors=" +
         std::to_string(bus.rx.decode_errors) + "\nbus_tx_sent=" + std::to_string(bus.tx.sent) +
         "\nbus_tx_dropped=" + std::to_string(bus.tx.dropped_deadline + bus.tx.dropped_queue_full) + "\n";
}

}  // namespace leash::runtime
