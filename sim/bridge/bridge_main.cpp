// leash_sim_bridge: the Bullet robot on a CAN interface (docs/can/bridge.md). The simulated devices answer as the
// ODrive axes and the IO node do, the simulated teacher teaches the circuit (or pick-and-place) through the
// joystick frames, the camera goes out through a frame file. It stops after --rounds completed laps or --max-s of wall time and prints (and
// writes to --report) what it counted.
//
//   leash_sim_bridge --interface vcan0 --frames /dev/shm/leash-camera --rounds 1 --radius-m 0.6 --max-s 50
//
// Exit code: 0 the rounds were completed, 1 not within --max-s (or stopped by a signal), 2 bad arguments, world
// or interface.

#include <time.h>

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "hal/can/transport/socketcan_transport.hpp"
#include "hal/linux/monotonic_clock.hpp"
#include "sim/bridge/builtin_world.hpp"
#include "sim/bridge/can_bridge.hpp"
#include "sim/world/world_file.hpp"

namespace {

namespace bridge = leash::sim::bridge;
namespace can = leash::hal::can;

struct Options {
  std::string interface_name = "vcan0";
  std::string world = "builtin:fig4";
  std::string frames = "/dev/shm/leash-camera";
  std::string report;
  std::string scenario = "circuit";
  int rounds = 1;
  double max_s = 0.0;
  /// Goes on this long after the rounds (or until SIGTERM), so the controller side's shutdown is seen on the bus.
  double linger_s = 0.0;
  double loop_period_s = 0.001;
  bridge::CanBridgeParameters bridge;
};

/// How long one loop (poll, step) took: a long one holds back every device's frames, as one render does.
struct LoopTimes {
  std::uint64_t loops = 0;
  std::uint64_t over_20ms = 0;  ///< loops longer than the IO node's shortest period
  double max_s = 0.0;
};

volatile std::sig_atomic_t g_stop = 0;

void request_stop(int /*signal*/) { g_stop = 1; }

void sleep_s(double seconds) {
  timespec duration{0, static_cast<long>(seconds * 1e9)};
  nanosleep(&duration, nullptr);
}

leash::sim::WorldLoad load_world(const std::string& name) {
  if (name == "builtin:fig4") return leash::sim::parse_world(bridge::kFig4WorldYaml, "builtin:fig4", "");
  return leash::sim::load_world_file(name);
}

/// key=value lines, so a shell test can read them with grep.
void write_report(std::FILE* out, const bridge::CanBridge& sim_bridge, const can::TransportCounters& bus,
                  double wall_s, std::uint64_t frames_published, const LoopTimes& loop) {
  using count = unsigned long long;
  const auto& rounds = sim_bridge.rounds();
  for (std::size_t i = 0; i < rounds.size(); ++i) {
    std::fprintf(out, "round=%zu object=%s corrections=%u sim_time_s=%.2f\n", i + 1, rounds[i].object,
                 rounds[i].corrections, rounds[i].sim_time_s);
  }
  const bridge::BridgeCounters& counters = sim_bridge.counters();
  std::fprintf(out, "rounds_completed=%zu\n", rounds.size());
  std::fprintf(out, "corrections=%u\n", sim_bridge.corrections());
  std::fprintf(out, "sim_time_s=%.2f\nwall_time_s=%.2f\nslipped_s=%.3f\n", sim_bridge.sim_time_s(), wall_s,
               counters.slipped_s);
  std::fprintf(out, "physics_ticks=%llu\npan_commands=%llu\ngripper_commands=%llu\nwheel_command_steps=%llu\n",
               count{counters.ticks}, count{counters.pan_commands}, count{counters.gripper_commands},
               count{counters.wheel_commands});
  std::fprintf(out, "camera_frames=%llu\n", count{frames_published});
  std::fprintf(out, "loops=%llu\nloops_over_20ms=%llu\nmax_loop_ms=%.1f\n", count{loop.loops}, count{loop.over_20ms},
               1e3 * loop.max_s);
  for (leash::WheelSide side : {leash::WheelSide::left, leash::WheelSide::right}) {
    const auto& axis = sim_bridge.axis(side).counters();
    const char* name = side == leash::WheelSide::left ? "left" : "right";
    std::fprintf(out, "%s_axis_commands=%llu\n", name, count{axis.commands});
    // The axis as the controller side left it: a stopped robot has set point 0 and state 1 (idle).
    const auto& device = sim_bridge.axis(side);
    std::fprintf(out, "%s_axis_state=%u\n%s_axis_setpoint_revps=%.3f\n", name,
                 static_cast<unsigned>(device.state()), name, static_cast<double>(device.velocity_setpoint_revps()));
  }
  const auto& io = sim_bridge.io_node();
  std::fprintf(out, "io_heartbeats=%llu\ncompass_frames=%llu\nultrasonic_frames=%llu\npan_status_frames=%llu\n",
               count{io.sent(can::emulator::IoFrame::heartbeat)}, count{io.sent(can::emulator::IoFrame::compass)},
               count{io.sent(can::emulator::IoFrame::ultrasonic)}, count{io.sent(can::emulator::IoFrame::pan_status)});
  std::fprintf(out, "gripper_status_frames=%llu\njoystick_frames=%llu\nlost_pan_commands=%llu\n",
               count{io.sent(can::emulator::IoFrame::gripper_status)}, count{io.sent(can::emulator::IoFrame::joystick)},
               count{io.lost_pan_commands()});
  std::fprintf(out, "bus_rx_frames=%llu\nbus_rx_decode_errors=%llu\nbus_tx_sent=%llu\nbus_tx_dropped=%llu\n",
               count{bus.rx.frames}, count{bus.rx.decode_errors}, count{bus.tx.sent},
               count{bus.tx.dropped_deadline + bus.tx.dropped_queue_full});
  const leash::sim::Pose2D pose = sim_bridge.pose();
  std::fprintf(out, "final_x_m=%.3f\nfinal_y_m=%.3f\n", pose.x_m, pose.y_m);
}

int run(const Options& options, const leash::sim::WorldDescription& world) {
  const leash::hal::MonotonicClock clock;
  const double start_s = clock.now_s();
  can::SocketCanTransport bus;
  leash::hal::SharedFrameWriter frames(options.frames);
  bridge::CanBridge sim_bridge(bus, world, options.bridge, start_s, &frames);
  const can::OpenResult opened = bus.open(options.interface_name.c_str());
  if (!opened.ok()) {
    std::fprintf(stderr, "leash_sim_bridge: %s\n", opened.message.c_str());
    return 2;
  }
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::printf("leash_sim_bridge: %s (circuit radius %.2f m) on %s, frames in %s\n",
              leash::sim::to_string(options.bridge.kind), options.bridge.circuit.radius_m,
              options.interface_name.c_str(), options.frames.c_str());
  std::fflush(stdout);
  std::size_t rounds_printed = 0;
  LoopTimes loop;
  double now_s = start_s;
  double rounds_done_s = -1.0;  ///< when the last round was completed
  while (g_stop == 0) {
    now_s = clock.now_s();
    if (options.max_s > 0.0 && now_s - start_s >= options.max_s) break;
    if (sim_bridge.rounds().size() >= static_cast<std::size_t>(options.rounds)) {
      if (rounds_done_s < 0.0) rounds_done_s = now_s;
      if (now_s - rounds_done_s >= options.linger_s) break;
    }
    bus.poll(now_s);
    sim_bridge.step(now_s);
    const double loop_s = clock.now_s() - now_s;
    ++loop.loops;
    if (loop_s > 0.020) ++loop.over_20ms;
    loop.max_s = std::max(loop.max_s, loop_s);
    for (; rounds_printed < sim_bridge.rounds().size(); ++rounds_printed) {
      const bridge::BridgeRound& round = sim_bridge.rounds()[rounds_printed];
      std::printf("leash_sim_bridge: round %zu (object %s) completed, %u corrections, sim time %.1f s, wall %.1f s\n",
                  rounds_printed + 1, round.object, round.corrections, round.sim_time_s, now_s - start_s);
      std::fflush(stdout);
    }
    sleep_s(options.loop_period_s);
  }
  write_report(stdout, sim_bridge, bus.counters(), now_s - start_s, frames.published(), loop);
  if (!options.report.empty()) {
    std::FILE* file = std::fopen(options.report.c_str(), "w");
    if (file == nullptr) {
      std::fprintf(stderr, "leash_sim_bridge: cannot write %s\n", options.report.c_str());
      return 2;
    }
    write_report(file, sim_bridge, bus.counters(), now_s - start_s, frames.published(), loop);
    std::fclose(file);
  }
  return sim_bridge.rounds().size() >= static_cast<std::size_t>(options.rounds) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  bridge::CanBridgeParameters& parameters = options.bridge;
  CLI::App app{"The Bullet robot on a CAN interface, taught the circuit or pick-and-place by the simulated teacher"};
  app.add_option("--interface", options.interface_name, "CAN interface (default vcan0)");
  app.add_option("--scenario", options.scenario, "circuit (default) or pick-and-place")
      ->check(CLI::IsMember({"circuit", "pick-and-place"}));
  app.add_option("--world", options.world, "world file, or builtin:fig4 (default: sim/worlds/fig4.yaml, built in)");
  app.add_option("--seed", parameters.robot.seed, "seed of the compass and camera noise (default 1)");
  app.add_option("--frames", options.frames, "camera frame file (default /dev/shm/leash-camera)");
  app.add_option("--report", options.report, "also write the report (key=value lines) to this file");
  app.add_option("--rounds", options.rounds, "stop after this many completed laps (default 1)")
      ->check(CLI::PositiveNumber);
  app.add_option("--linger-s", options.linger_s,
                 "after the rounds, go on this long or until SIGTERM, then report the axes' last state (default 0)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-s", options.max_s, "stop after this much wall time; 0: no limit (default)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--radius-m", parameters.circuit.radius_m, "circuit radius around the room's centre (default 1.2)")
      ->check(CLI::Range(0.3, 2.5));
  app.add_option("--left-node", parameters.ids.left_axis, "node id of the left ODrive axis (default 0)");
  app.add_option("--right-node", parameters.ids.right_axis, "node id of the right ODrive axis (default 1)");
  app.add_option("--io-node", parameters.ids.io_node, "node id of the IO node (default 8)");
  CLI11_PARSE(app, argc, argv);
  parameters.kind =
      options.scenario == "circuit" ? leash::sim::ScenarioKind::circuit : leash::sim::ScenarioKind::pick_and_place;
  if (!can::valid(parameters.ids)) {
    std::fprintf(stderr, "leash_sim_bridge: node ids must be 0 to 63 and distinct\n");
    return 2;
  }
  const leash::sim::WorldLoad world = load_world(options.world);
  if (!world.ok()) {
    std::fprintf(stderr, "leash_sim_bridge: %s\n", world.describe().c_str());
    return 2;
  }
  try {
    return run(options, world.world());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "leash_sim_bridge: %s\n", error.what());
    return 2;
  }
}
