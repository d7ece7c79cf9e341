// leash_can_emulator: plays the two ODrive axes and the IO node on a CAN interface (docs/can/drivers.md), so the CAN
// drivers can be run and tested without hardware.
//
//   leash_can_emulator --interface vcan0 --duration-s 10 --inject-error-bits 0x800 --inject-error-s 5

#include <time.h>

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "hal/can/emulator/emulator.hpp"
#include "hal/can/transport/socketcan_transport.hpp"
#include "hal/linux/monotonic_clock.hpp"

namespace {

namespace can = leash::hal::can;

struct Options {
  std::string interface_name = "vcan0";
  std::string devices = "all";
  can::emulator::EmulatorParameters emulator;
  double duration_s = 0.0;
  double step_s = 0.001;
  std::uint32_t inject_error_bits = 0;
  double inject_error_s = 0.0;
  bool inject_error_right = false;
  bool legacy_heartbeat = false;
};

volatile std::sig_atomic_t g_stop = 0;

void request_stop(int /*signal*/) { g_stop = 1; }

void sleep_s(double seconds) {
  timespec duration{0, static_cast<long>(seconds * 1e9)};
  nanosleep(&duration, nullptr);
}

void print_counters(const can::TransportCounters& counters) {
  using count = unsigned long long;
  std::printf("rx frames %llu dispatched %llu unknown_id %llu wrong_length %llu decode_errors %llu\n",
              count{counters.rx.frames}, count{counters.rx.dispatched}, count{counters.rx.unknown_id},
              count{counters.rx.wrong_length}, count{counters.rx.decode_errors});
  std::printf("tx sent %llu dropped_deadline %llu dropped_queue_full %llu errors %llu\n", count{counters.tx.sent},
              count{counters.tx.dropped_deadline}, count{counters.tx.dropped_queue_full}, count{counters.tx.errors});
  std::printf("error frames %llu bus-off %llu restarts %llu\n", count{counters.bus.error_frames},
              count{counters.bus.bus_off}, count{counters.bus.restarts});
}

int run(const Options& options) {
  const leash::hal::MonotonicClock clock;
  const double start_s = clock.now_s();
  can::SocketCanTransport bus;
  can::emulator::Emulator emulator(bus, options.emulator, start_s);
  const can::OpenResult opened = bus.open(options.interface_name.c_str());
  if (!opened.ok()) {
    std::fprintf(stderr, "leash_can_emulator: %s\n", opened.message.c_str());
    return 2;
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::printf("leash_can_emulator: playing %s on %s\n", options.devices.c_str(), options.interface_name.c_str());
  std::fflush(stdout);
  can::emulator::OdriveAxisDevice* faulty_axis =
      options.inject_error_bits == 0
          ? nullptr
          : emulator.axis(options.inject_error_right ? leash::WheelSide::right : leash::WheelSide::left);
  while (g_stop == 0) {
    const double now_s = clock.now_s();
    if (options.duration_s > 0.0 && now_s - start_s >= options.duration_s) break;
    if (faulty_axis != nullptr && now_s - start_s >= options.inject_error_s) {
      faulty_axis->inject_error(options.inject_error_bits);
      faulty_axis = nullptr;
    }
    bus.poll(now_s);
    emulator.step(now_s);
    sleep_s(options.step_s);
  }
  print_counters(bus.counters());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  can::emulator::EmulatorParameters& emulator = options.emulator;
  CLI::App app{"Plays leash's ODrive axes and IO node on a CAN interface"};
  app.add_option("--interface", options.interface_name, "CAN interface to play on (default vcan0)");
  app.add_option("--left-node", emulator.ids.left_axis, "node id of the left ODrive axis (default 0)");
  app.add_option("--right-node", emulator.ids.right_axis, "node id of the right ODrive axis (default 1)");
  app.add_option("--io-node", emulator.ids.io_node, "node id of the IO node (default 8)");
  app.add_option("--devices", options.devices, "which nodes to play: all, axes or io (default all)")
      ->check(CLI::IsMember({"all", "axes", "io"}));
  app.add_option("--duration-s", options.duration_s, "stop after this long; 0 runs until SIGINT or SIGTERM")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--step-s", options.step_s, "loop period (default 0.001)")->check(CLI::Range(0.0001, 0.01));
  app.add_option("--heading-rad", emulator.initial_heading_rad, "compass heading in [0, 2 pi)")
      ->check(CLI::Range(0.0, 6.2831));
  app.add_option("--range-m", emulator.initial_range_m, "ultrasonic range in [0, 10]")->check(CLI::Range(0.0, 10.0));
  app.add_option("--inject-error-bits", options.inject_error_bits, "ODrive axis error bits to raise (0x800: watchdog)");
  app.add_option("--inject-error-s", options.inject_error_s, "when to raise them, seconds after start")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--inject-error-right", options.inject_error_right, "raise them on the right axis, not the left");
  app.add_flag("--legacy-heartbeat", options.legacy_heartbeat, "heartbeats without firmware 0.5.2's flag bits");
  CLI11_PARSE(app, argc, argv);
  emulator.play_axes = options.devices != "io";
  emulator.play_io_node = options.devices != "axes";
  emulator.firmware_flags = !options.legacy_heartbeat;
  if (!can::valid(emulator.ids)) {
    std::fprintf(stderr, "leash_can_emulator: node ids must be 0 to 63 and distinct\n");
    return 2;
  }
  try {
    return run(options);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "leash_can_emulator: %s\n", error.what());
    return 2;
  }
}
