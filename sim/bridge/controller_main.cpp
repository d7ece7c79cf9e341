// leash_bridge_controller: the onboard controller as it runs on the robot, the firmware Controller fed by the CAN
// drivers through hal::RobotIo at 20 Hz on CLOCK_MONOTONIC, with its camera read from the CAN bridge's frame file
// instead of V4L2 (docs/can/bridge.md). It knows nothing of the simulation: what it learns, it learns from the bus
// and the frames.
//
//   leash_bridge_controller --interface vcan0 --frames /dev/shm/leash-camera --duration-s 60
//
// On exit (--duration-s, SIGINT or SIGTERM) it prints what it counted, key=value, and exits 0; 2 on bad arguments
// or interface.

#include <time.h>

#include <algorithm>
#include <array>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "firmware/control/controller.hpp"
#include "hal/can/drivers/can_robot.hpp"
#include "hal/can/transport/socketcan_transport.hpp"
#include "hal/linux/monotonic_clock.hpp"
#include "hal/linux/shared_frame_camera.hpp"

namespace {

namespace can = leash::hal::can;

struct Options {
  std::string interface_name = "vcan0";
  std::string frames = "/dev/shm/leash-camera";
  double duration_s = 0.0;
  double control_period_s = 0.05;  ///< the controller's 20 Hz
  double poll_period_s = 0.002;    ///< the bus is read this often between steps, so no driver sees a frame late
  can::CanNodeIds ids;
};

/// What the loop saw, for the report.
struct LoopCounters {
  std::uint64_t steps = 0;
  std::uint64_t late_steps = 0;      ///< started more than half a period after their slot
  double max_step_s = 0.0;           ///< the longest read-step-apply
  double total_step_s = 0.0;
  std::uint64_t moving_steps = 0;    ///< wheels commanded non-zero
  std::uint64_t taught_steps = 0;    ///< the teacher was correcting (the controller's own view of the joystick)
  std::array<std::uint64_t, 6> safety_stop_steps{};  ///< per leash::SafetyStop
  /// Safety stops once the robot had moved: not the start-up wait for every device's first frames, but inputs
  /// that went stale or faulted during the run (on a starved CPU, frames that came late).
  std::uint64_t safety_stop_steps_after_start = 0;
  double first_move_s = -1.0;  ///< from the program's start to the first non-zero wheel command
};

volatile std::sig_atomic_t g_stop = 0;

void request_stop(int /*signal*/) { g_stop = 1; }

void sleep_until(double monotonic_s) {
  timespec until{};
  until.tv_sec = static_cast<time_t>(monotonic_s);
  until.tv_nsec = static_cast<long>((monotonic_s - static_cast<double>(until.tv_sec)) * 1e9);
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr);
}

void print_report(const LoopCounters& loop, const leash::Controller<leash::DefaultCapacity>& controller,
                  const can::CanRobot& robot, const leash::hal::SharedFrameCamera& camera,
                  const can::TransportCounters& bus) {
  using count = unsigned long long;
  const auto& network = controller.navigator().network();
  std::printf("steps=%llu\nlate_steps=%llu\n", count{loop.steps}, count{loop.late_steps});
  std::printf("mean_step_ms=%.3f\nmax_step_ms=%.3f\n",
              loop.steps == 0 ? 0.0 : 1e3 * loop.total_step_s / static_cast<double>(loop.steps), 1e3 * loop.max_step_s);
  std::printf("moving_steps=%llu\ntaught_steps=%llu\n", count{loop.moving_steps}, count{loop.taught_steps});
  std::printf("first_move_s=%.2f\nsafety_stop_steps_after_start=%llu\n", loop.first_move_s,
              count{loop.safety_stop_steps_after_start});
  std::printf("place_cells=%zu\ncontexts=%zu\n", network.place_cells.size(), network.contexts.size());
  for (std::size_t stop = 1; stop < loop.safety_stop_steps.size(); ++stop) {
    std::printf("safety_stop_%s_steps=%llu\n", leash::to_string(static_cast<leash::SafetyStop>(stop)),
                count{loop.safety_stop_steps[stop]});
  }
  std::printf("camera_frames=%llu\ncamera_torn=%llu\ncamera_missing_reads=%llu\n", count{camera.counters().delivered},
              count{camera.counters().torn}, count{camera.counters().missing});
  std::printf("io_node_restarts=%llu\n", count{robot.heartbeat.restarts()});
  std::printf("bus_rx_frames=%llu\nbus_rx_dispatched=%llu\nbus_rx_decode_errors=%llu\nbus_rx_unknown_id=%llu\n",
              count{bus.rx.frames}, count{bus.rx.dispatched}, count{bus.rx.decode_errors}, count{bus.rx.unknown_id});
  std::printf("bus_tx_sent=%llu\nbus_tx_dropped=%llu\n", count{bus.tx.sent},
              count{bus.tx.dropped_deadline + bus.tx.dropped_queue_full});
  std::fflush(stdout);
}

int run(const Options& options) {
  leash::hal::MonotonicClock clock;
  can::SocketCanTransport bus;
  leash::hal::SharedFrameCamera camera(options.frames, clock);
  can::CanRobot robot(bus, clock, camera, options.ids);
  const can::OpenResult opened = bus.open(options.interface_name.c_str());
  if (!opened.ok()) {
    std::fprintf(stderr, "leash_bridge_controller: %s\n", opened.message.c_str());
    return 2;
  }
  // The network is a few megabytes of fixed memory: on the heap, not the stack.
  auto controller = std::make_unique<leash::Controller<leash::DefaultCapacity>>(leash::ControllerParameters{});
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::printf("leash_bridge_controller: on %s, camera from %s\n", options.interface_name.c_str(),
              options.frames.c_str());
  std::fflush(stdout);

  robot.wheels.start();
  LoopCounters loop;
  const double start_s = clock.now_s();
  double next_step_s = start_s;
  while (g_stop == 0) {
    double now_s = clock.now_s();
    if (options.duration_s > 0.0 && now_s - start_s >= options.duration_s) break;
    bus.poll(now_s);
    if (now_s < next_step_s) {
      sleep_until(std::min(next_step_s, now_s + options.poll_period_s));
      continue;
    }
    if (now_s - next_step_s > options.control_period_s / 2) ++loop.late_steps;
    // Slots missed while late are not made up for: the next step is a period from this one's slot or from now.
    next_step_s = std::max(next_step_s + options.control_period_s, now_s);
    const leash::ControllerCommand command = controller->step(robot.io.read_snapshot());
    robot.io.apply(command);
    bus.poll(clock.now_s());  // the commands go on the wire now, not at the next poll
    const double step_s = clock.now_s() - now_s;
    ++loop.steps;
    loop.total_step_s += step_s;
    loop.max_step_s = std::max(loop.max_step_s, step_s);
    if (command.wheels.left_radps != 0.0F || command.wheels.right_radps != 0.0F) {
      ++loop.moving_steps;
      if (loop.first_move_s < 0.0) loop.first_move_s = now_s - start_s;
    }
    if (controller->navigator().state().interaction) ++loop.taught_steps;
    ++loop.safety_stop_steps[static_cast<std::size_t>(command.safety_stop)];
    if (command.safety_stop != leash::SafetyStop::none && loop.first_move_s >= 0.0) {
      ++loop.safety_stop_steps_after_start;
    }
  }
  robot.wheels.stop();
  bus.poll(clock.now_s());
  print_report(loop, *controller, robot, camera, bus.counters());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"The onboard controller on CAN drivers, its camera from the CAN bridge's frame file"};
  app.add_option("--interface", options.interface_name, "CAN interface (default vcan0)");
  app.add_option("--frames", options.frames, "camera frame file written by leash_sim_bridge");
  app.add_option("--duration-s", options.duration_s, "stop after this long; 0 runs until SIGINT or SIGTERM")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--left-node", options.ids.left_axis, "node id of the left ODrive axis (default 0)");
  app.add_option("--right-node", options.ids.right_axis, "node id of the right ODrive axis (default 1)");
  app.add_option("--io-node", options.ids.io_node, "node id of the IO node (default 8)");
  CLI11_PARSE(app, argc, argv);
  if (!can::valid(options.ids)) {
    std::fprintf(stderr, "leash_bridge_controller: node ids must be 0 to 63 and distinct\n");
    return 2;
  }
  try {
    return run(options);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "leash_bridge_controller: %s\n", error.what());
    return 2;
  }
}
