#pragma once
// leash's side and the emulated devices' side of one vcan bus, each with its own SocketCanTransport, stepped in one
// thread on the monotonic clock: every step polls the devices' bus, steps the emulator, polls leash's bus. Every
// wait is bounded.

#include <time.h>

#include <functional>

#include <catch2/catch.hpp>

#include "hal/can/emulator/emulator.hpp"
#include "hal/can/transport/socketcan_transport.hpp"
#include "hal/linux/monotonic_clock.hpp"

namespace leash::vcan_test {

inline void sleep_s(double seconds) {
  timespec duration{0, static_cast<long>(seconds * 1e9)};
  nanosleep(&duration, nullptr);
}

struct CanRig {
  hal::MonotonicClock clock;
  hal::can::SocketCanTransport leash_bus;
  hal::can::SocketCanTransport device_bus;
  hal::can::emulator::Emulator devices;

  explicit CanRig(const hal::can::emulator::EmulatorParameters& parameters = {})
      : devices(device_bus, parameters, clock.now_s()) {}

  /// Opens both transports on the interface, after the drivers have subscribed (filters follow subscriptions).
  void open(const char* interface_name = "vcan0") {
    const hal::can::OpenResult devices_opened = device_bus.open(interface_name);
    INFO(devices_opened.message);
    REQUIRE(devices_opened.ok());
    const hal::can::OpenResult leash_opened = leash_bus.open(interface_name);
    INFO(leash_opened.message);
    REQUIRE(leash_opened.ok());
  }

  void step() {
    const double now_s = clock.now_s();
    device_bus.poll(now_s);
    devices.step(now_s);
    leash_bus.poll(clock.now_s());
  }

  /// Steps every 0.5 ms for duration_s, calling control_step every 50 ms (the control loop's period).
  void run(double duration_s, const std::function<void()>& control_step = [] {}) {
    const double start_s = clock.now_s();
    double next_control_s = start_s;
    while (clock.now_s() - start_s < duration_s) {
      step();
      if (clock.now_s() >= next_control_s) {
        control_step();
        next_control_s += 0.05;
      }
      sleep_s(0.0005);
    }
  }

  /// Steps until done() or timeout_s; returns how long it took, or a negative time when it timed out.
  double run_until(const std::function<bool()>& done, double timeout_s,
                   const std::function<void()>& control_step = [] {}) {
    const double start_s = clock.now_s();
    double next_control_s = start_s;
    while (clock.now_s() - start_s < timeout_s) {
      step();
      if (clock.now_s() >= next_control_s) {
        control_step();
        next_control_s += 0.05;
      }
      if (done()) return clock.now_s() - start_s;
      sleep_s(0.0005);
    }
    return -1.0;
  }
};

}  // namespace leash::vcan_test
