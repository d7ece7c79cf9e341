#include "host/runtime/runtime.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "hal/linux/monotonic_clock.hpp"
#include "host/runtime/control_cycle.hpp"
#include "host/runtime/loop_timer.hpp"
#include "host/runtime/loop_watchdog.hpp"
#include "host/runtime/memory_store.hpp"
#include "host/runtime/realtime.hpp"
#include "host/runtime/robot_devices.hpp"
#include "host/runtime/signals.hpp"
#include "host/telemetry/controller_adapter.hpp"
#include "host/telemetry/telemetry_bridge.hpp"

namespace leash::runtime {
namespace {

/// What the loop counted, for the exit report.
struct LoopCounters {
  std::uint64_t steps = 0;
  std::uint64_t taught_steps = 0;  ///< the teacher was correcting (the controller's own view of the joystick)
  double total_step_s = 0.0;        ///< read, step, apply and flush, summed: the work, not the sleep
  double max_step_s = 0.0;
  std::array<std::uint64_t, 6> supervisor_steps{};  ///< per SupervisorState
  std::uint64_t saves_requested = 0;
  std::uint64_t telemetry_dropped = 0;
};

/// A change of the supervisor's state, with its cause when the controller stopped on a sensor. The latched states
/// wait for an operator, so they are warnings; the others come and go by themselves (their steps are counted in the
/// exit report) and are for debugging.
void log_transition(const Logger& log, SupervisorState from, const CycleOutput& step) {
  const SupervisorState to = step.supervisor.state;
  const bool latched = to == SupervisorState::loop_stalled || to == SupervisorState::motor_fault;
  const LogLevel level = latched ? LogLevel::warning : LogLevel::debug;
  if (!log.enabled(level)) return;
  std::string line = std::string("supervisor: ") + to_string(from) + " -> " + to_string(to) + ", motors " +
                     to_string(step.supervisor.motors);
  if (step.command.safety_stop != SafetyStop::none) {
    line += std::string(" (") + to_string(step.command.safety_stop) + " " +
            to_string(static_cast<SampleStatus>(step.command.safety_stop_status)) + ")";
  }
  log.log(level, line);
}

/// The DDS process (host/telemetry/telemetry_bridge.hpp), started and restarted from here, when telemetry or remote
/// teaching is on: it publishes the one and reads the other, whose channel goes to the teacher's joystick.
std::unique_ptr<telemetry::TelemetryBridge> start_dds_process(const RuntimeConfig& config, RobotDevices& devices,
                                                              const Logger& log) {
  const bool remote_teaching = config.joystick.source == JoystickSource::remote;
  if (!config.telemetry.enabled && !remote_teaching) return nullptr;
  telemetry::BridgeParameters parameters;
  parameters.program = telemetry::bridge_program_beside();
  parameters.telemetry = config.telemetry.enabled;
  parameters.participant.domain_id = config.telemetry.domain_id;
  parameters.participant.config_file = config.telemetry.cyclone_config;
  if (remote_teaching) {
    parameters.remote_teaching = {config.joystick.remote.credentials_dir, config.joystick.remote.domain_id,
                                  config.joystick.remote.cyclone_config};
  }
  auto bridge = std::make_unique<telemetry::TelemetryBridge>(parameters);
  if (remote_teaching) devices.teacher_joystick().attach_remote(bridge->remote_joy());
  const std::string process = " from process " + std::to_string(bridge->status().pid) + " (" + parameters.program + ")";
  if (config.telemetry.enabled) {
    log.info("telemetry: publishing on DDS domain " + std::to_string(config.telemetry.domain_id) + process);
  }
  if (remote_teaching) {
    log.info("joystick: remote teaching read on DDS domain " + std::to_string(config.joystick.remote.domain_id) +
             process);
  }
  return bridge;
}

/// How often the DDS process had to be started: a restart is a warning, and the report's counts say it.
void report_dds_process(const telemetry::BridgeStatus& status, const Logger& log) {
  if (status.exits > 0) {
    log.warning("telemetry: the DDS process ended " + std::to_string(status.exits) + " times (" +
                std::to_string(status.hangs) + " hung) and was restarted (last: " +
                (status.last_exit_signal != 0 ? "signal " + std::to_string(status.last_exit_signal)
                                              : "exit code " + std::to_string(status.last_exit_code)) + ")");
  }
  std::printf("telemetry_process_starts=%llu\ntelemetry_process_exits=%llu\ntelemetry_process_hangs=%llu\n",
              static_cast<unsigned long long>(status.starts), static_cast<unsigned long long>(status.exits),
              static_cast<unsigned long long>(status.hangs));
  std::fflush(stdout);
}

/// Memory and devices up to (not including) activation; nullptr after saying why, with `exit_code` set.
std::unique_ptr<RobotDevices> bring_up(const RuntimeConfig& config, hal::Clock& clock, RuntimeController& controller,
                                       const Logger& log, int& exit_code) {
  // On the heap: a network is megabytes. Loaded beside the controller's, then handed over with what depends on it.
  auto network = std::make_unique<RuntimeNetwork>(config.controller.navigator.network);
  const MemoryStartResult memory = start_memory(config.memory.file, *network);
  if (memory.stale_removed > 0) {
    log.info("memory: removed " + std::to_string(memory.stale_removed) + " temporary file(s) of an interrupted save");
  }
  if (memory.outcome == MemoryStart::refused) {
    log.error(memory.message);
    exit_code = kExitMemory;
    return nullptr;
  }
  if (memory.outcome == MemoryStart::loaded) controller.mutable_navigator().load_network(*network);
  log.info(memory.message);

  auto devices = make_robot_devices(config, clock);
  const std::string configured = devices->configure();
  if (!configured.empty()) {
    log.error("configure: " + configured);
    exit_code = kExitDevice;
    return nullptr;
  }
  log.info("devices: configured (" + std::string(to_string(config.devices)) + ", camera " +
               to_string(config.camera.source) + ", joystick " + to_string(config.joystick.source) + ")");
  if (config.joystick.source == JoystickSource::remote) {
    log.info("joystick: remote teaching on DDS domain " + std::to_string(config.joystick.remote.domain_id) +
                 " with the robot's credentials in " + config.joystick.remote.credentials_dir);
  }
  const std::string not_ready = check_ready(*devices, clock, config.control.check_timeout_s);
  if (!not_ready.empty()) {
    log.error("check: devices not ready:\n" + not_ready);
    exit_code = kExitDevice;
    return nullptr;
  }
  log.info("devices: every first sample ok");
  return devices;
}

void print_report(const LoopCounters& loop, const LoopTimer& timer, const RuntimeController& controller,
                  const NetworkSaver& saver, const RobotDevices& devices) {
  using count = unsigned long long;
  const PeriodStatistics periods = timer.statistics();
  std::printf("steps=%llu\noverruns=%llu\n", count{loop.steps}, count{timer.overruns()});
  std::printf("step_mean_ms=%.3f\nstep_max_ms=%.3f\n",
              loop.steps == 0 ? 0.0 : 1e3 * loop.total_step_s / static_cast<double>(loop.steps), 1e3 * loop.max_step_s);
  std::printf("period_median_ms=%.3f\nperiod_p99_ms=%.3f\nperiod_max_ms=%.3f\nperiod_min_ms=%.3f\n",
              1e3 * periods.median_s, 1e3 * periods.p99_s, 1e3 * periods.max_s, 1e3 * periods.min_s);
  for (std::size_t state = 0; state < loop.supervisor_steps.size(); ++state) {
    std::printf("supervisor_%s_steps=%llu\n", to_string(static_cast<SupervisorState>(state)),
                count{loop.supervisor_steps[state]});
  }
  const auto& network = controller.navigator().network();
  std::printf("place_cells=%zu\ncontexts=%zu\n", network.place_cells.size(), network.contexts.size());
  std::printf("taught_steps=%llu\n", count{loop.taught_steps});
  std::printf("autosaves=%llu\nsave_failures=%llu\ntelemetry_dropped=%llu\n", count{saver.saves()},
              count{saver.failures()}, count{loop.telemetry_dropped});
  std::printf("%s", devices.report().c_str());
  std::fflush(stdout);
}

/// The control loop from activation to the stop request: one control step per period, its telemetry, and the
/// autosaves. The objects it uses outlive it.
class ControlLoop {
 public:
  ControlLoop(const RuntimeConfig& config, const Logger& log, hal::Clock& clock, RuntimeController& controller,
              RobotDevices& devices, telemetry::TelemetryRings* telemetry, NetworkSaver& saver)
      : config_(config),
        log_(log),
        clock_(clock),
        controller_(controller),
        devices_(devices),
        telemetry_(telemetry),
        saver_(saver),
        cycle_(config),
        timer_(1.0 / config.control.rate_hz) {}

  /// Runs until a stop signal, or for `duration_s` (0: no limit).
  void run(double duration_s) {
    char running[160];
    std::snprintf(running, sizeof running, "running at %g Hz; autosave every %g s to ", config_.control.rate_hz,
                  config_.memory.autosave_period_s);
    log_.info(running + config_.memory.file);
    LoopWatchdog watchdog([this] { devices_.emergency_stop(); },
                          WatchdogParameters{.stall_after_s = config_.control.stall_after_s, .check_period_s = 0.02});
    const double start_s = clock_.now_s();
    last_step_s_ = start_s;
    next_autosave_s_ = start_s + config_.memory.autosave_period_s;
    timer_.start();
    while (true) {
      const SignalRequests requests = take_signal_requests();
      if (requests.stop) break;
      const double now_s = clock_.now_s();
      if (duration_s > 0.0 && now_s - start_s >= duration_s) break;
      note_requests(requests);
      const CycleOutput step = control_step(now_s, requests.reset);
      watchdog.kick();
      if (telemetry_ != nullptr) publish(step);
      autosave(now_s);
      // A signal cuts the sleep short; only a stop ends the wait early (it is seen at the top of the loop).
      while (!timer_.wait_next() && !stop_requested()) {
      }
    }
  }

  const LoopCounters& counters() const { return counters_; }
  const LoopTimer& timer() const { return timer_; }

 private:
  void note_requests(const SignalRequests& requests) {
    save_pending_ = save_pending_ || requests.save;
    if (requests.save) {
      ++counters_.saves_requested;
      log_.notice("memory: save requested (SIGUSR1)");
    }
    if (requests.reset) log_.notice("supervisor: reset requested (SIGUSR2)");
  }

  /// Read, step, apply and flush; counts the step and logs a change of the supervisor's state.
  CycleOutput control_step(double now_s, bool reset_requested) {
    devices_.poll(now_s);
    const CycleOutput step = cycle_.run(controller_, devices_.io(),
                                        CycleInput{.motor_error = devices_.motor_error(),
                                                   .last_step_s = last_step_s_,
                                                   .reset_requested = reset_requested});
    devices_.poll(clock_.now_s());  // the commands go on the wire now, not at the next step
    last_step_s_ = clock_.now_s();
    counters_.total_step_s += last_step_s_ - now_s;
    counters_.max_step_s = std::max(counters_.max_step_s, last_step_s_ - now_s);
    ++counters_.steps;
    ++counters_.supervisor_steps[static_cast<std::size_t>(step.supervisor.state)];
    if (step.supervisor.state != supervisor_state_) {
      log_transition(log_, supervisor_state_, step);
      supervisor_state_ = step.supervisor.state;
    }
    if (controller_.navigator().state().interaction) ++counters_.taught_steps;
    return step;
  }

  void publish(const CycleOutput& step) {
    telemetry::fill_stream_sample(controller_.navigator(), step.snapshot, step.command, config_.controller.drive,
                                   sample_);
    const telemetry::StepEvents step_events = events_.detect(controller_.navigator().state());
    for (std::size_t i = 0; i < step_events.count; ++i) telemetry_->push(step_events.events[i]);
    if (!telemetry_->push(sample_)) ++counters_.telemetry_dropped;
  }

  void autosave(double now_s) {
    if (now_s >= next_autosave_s_) {
      save_pending_ = true;
      next_autosave_s_ = now_s + config_.memory.autosave_period_s;
    }
    // A save still being written is not waited for: the request stays pending until the saver is free.
    if (save_pending_ && saver_.request(controller_.navigator().network())) save_pending_ = false;
  }

  const RuntimeConfig& config_;
  const Logger& log_;
  hal::Clock& clock_;
  RuntimeController& controller_;
  RobotDevices& devices_;
  telemetry::TelemetryRings* telemetry_;
  NetworkSaver& saver_;
  ControlCycle cycle_;
  LoopTimer timer_;
  telemetry::StreamSample sample_;
  telemetry::EventDetector events_;
  LoopCounters counters_;
  double last_step_s_ = 0.0;
  double next_autosave_s_ = 0.0;
  bool save_pending_ = false;
  SupervisorState supervisor_state_ = SupervisorState::starting;
};

/// After the loop: motors first, then the last save and the report. The exit code says whether the memory was saved.
int shut_down(const RuntimeConfig& config, const Logger& log, RuntimeController& controller, RobotDevices& devices,
              NetworkSaver& saver, const ControlLoop& loop) {
  // Zero velocity, then idle, on the wire before anything slower happens.
  devices.stop_motors();
  devices.flush(0.1);
  log.notice("stopping: motors stopped (zero velocity, then idle)");
  saver.wait_idle();
  const FileStatus saved = save_memory(config.memory.file, controller.navigator().network());
  if (saved.ok()) {
    log.info("memory: saved " + config.memory.file + " (" +
             std::to_string(controller.navigator().network().place_cells.size()) + " place cells)");
  } else {
    log.error("memory: save failed: " + saved.message);
  }
  print_report(loop.counters(), loop.timer(), controller, saver, devices);
  return saved.ok() ? kExitOk : kExitSaveFailed;
}

/// Real-time scheduling and locked memory as the config asks; a shortfall is a warning, not a stop.
void enter_realtime_as_configured(const ControlConfig& control, const Logger& log) {
  const RealtimeOutcome realtime = enter_realtime(control.realtime_priority, control.lock_memory);
  const bool as_asked =
      (realtime.fifo || control.realtime_priority == 0) && (realtime.locked || !control.lock_memory);
  log.log(as_asked ? LogLevel::info : LogLevel::warning, realtime.message);
}

}  // namespace

int run_robot(const RuntimeConfig& config, const RunOptions& options, const Logger& log) {
  install_signal_handlers();
  hal::MonotonicClock clock;
  // A few megabytes of fixed memory: on the heap, made once.
  auto controller = std::make_unique<RuntimeController>(config.controller);
  int exit_code = kExitOk;
  std::unique_ptr<RobotDevices> devices = bring_up(config, clock, *controller, log, exit_code);
  if (!devices) return exit_code;
  std::unique_ptr<telemetry::TelemetryBridge> bridge;
  try {
    bridge = start_dds_process(config, *devices, log);
  } catch (const std::exception& error) {
    log.error(std::string("telemetry: ") + error.what());
    return kExitDevice;
  }
  NetworkSaver saver(config.memory.file);
  enter_realtime_as_configured(config.control, log);

  devices->activate();
  ControlLoop loop(config, log, clock, *controller, *devices,
                   config.telemetry.enabled ? &bridge->rings() : nullptr, saver);
  loop.run(options.duration_s);
  const int code = shut_down(config, log, *controller, *devices, saver, loop);
  if (bridge) report_dds_process(bridge->status(), log);
  return code;
}

int check_robot(const RuntimeConfig& config, const Logger& log) {
  hal::MonotonicClock clock;
  int exit_code = kExitOk;
  auto network = std::make_unique<RuntimeNetwork>(config.controller.navigator.network);
  const MemoryStartResult memory = start_memory(config.memory.file, *network);
  log.log(memory.outcome == MemoryStart::refused ? LogLevel::error : LogLevel::info, memory.message);
  auto devices = make_robot_devices(config, clock);
  const std::string configured = devices->configure();
  if (!configured.empty()) {
    log.error("configure: " + configured);
    return kExitDevice;
  }
  // The same wait as bring-up, then one more probe for the table.
  const std::string not_ready = check_ready(*devices, clock, config.control.check_timeout_s);
  const double now_s = clock.now_s();
  devices->poll(now_s);
  std::printf("%s", format_probe_table(devices->probe(now_s)).c_str());
  std::fflush(stdout);
  if (!not_ready.empty()) {
    log.error("check: devices not ready:\n" + not_ready);
    exit_code = kExitDevice;
  }
  if (memory.outcome == MemoryStart::refused) exit_code = kExitMemory;
  return exit_code;
}

}  // namespace leash::runtime
