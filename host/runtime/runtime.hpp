#pragma once
// The onboard runtime (leash_runtime, docs/runtime.md): one process runs the robot.
//
//   run    memory (sweep stale temporaries, load or start empty; a file that does not load refuses the start)
//          -> devices: configure, check (first samples ok within control.check_timeout_s), activate
//          -> SCHED_FIFO and mlockall where permitted -> telemetry, when configured
//          -> the control loop at control.rate_hz: poll the bus, read, Controller::step, SafetySupervisor, apply,
//             flush, kick the LoopWatchdog, publish, save when due (autosave period, SIGUSR1)
//          -> on SIGTERM or SIGINT: motors stop (zero velocity, then idle), the memory is saved, exit 0
//   check  memory and devices as for run, without activating anything; prints the status table
//
// Exit codes: 0 ok; 1 a device failed (configure or check), or telemetry could not start; 3 the memory file does
// not load (it is left untouched); 4 the memory could not be saved at shutdown. The config's own errors (exit 2)
// are the caller's (load_config).

#include "host/runtime/log/logger.hpp"
#include "host/runtime/runtime_config.hpp"

namespace leash::runtime {

enum ExitCode : int {
  kExitOk = 0,
  kExitDevice = 1,
  kExitConfig = 2,
  kExitMemory = 3,
  kExitSaveFailed = 4,
};

struct RunOptions {
  double duration_s = 0.0;  ///< stop as on SIGTERM after this long; 0: only on a signal
};

/// Runs the robot until a stop signal (or duration_s); the exit code. Log lines go to `log`, the exit report
/// (key=value lines) to stdout.
int run_robot(const RuntimeConfig& config, const RunOptions& options, const Logger& log);

/// Probes every device and prints the status table to stdout; 0 when every device is ok.
int check_robot(const RuntimeConfig& config, const Logger& log);

}  // namespace leash::runtime
