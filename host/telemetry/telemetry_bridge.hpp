#pragma once
// DDS out of the control process (docs/telemetry.md, "DDS in a process of its own"). Anchor: PX4 keeps DDS out of
// its flight loop, behind the uXRCE-DDS agent. The control thread pushes into TelemetryRings in shared memory, a
// copy and two atomic stores as in process; leash_telemetry_bridge, a child process, drains them into DDS. A
// supervisor thread here starts the child again whenever it exits or is killed. While it is down the rings fill
// and the pushes that find them full are counted as drops, which the next child publishes in telemetry_stats: the
// samples lost. A fault in Cyclone (a peer's malformed type, a bug) costs telemetry a moment, never the loop.

#include <sys/types.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "host/telemetry/dds_participant.hpp"
#include "host/telemetry/remote_command.hpp"
#include "host/telemetry/shared_telemetry_rings.hpp"

namespace leash::telemetry {

struct BridgeParameters {
  /// The leash_telemetry_bridge program (bridge_program_beside() finds the one installed with the caller).
  std::string program;
  ParticipantParameters participant;
  /// The first start must have its DDS writers within this (plus the wait below), or the constructor fails with
  /// the child's exit.
  double start_timeout_s = 10.0;
  /// The first start waits up to this long for a subscriber on every topic before the constructor returns (0: none).
  double wait_for_subscribers_s = 0.0;
  /// A child that died is started again after this (a child that cannot start at all is not spun on).
  double restart_delay_s = 0.2;
  /// How often the supervisor looks at the child and copies remote teaching's counters into the rings.
  double monitor_period_s = 0.02;
  /// Remote teaching's counters (RemoteJoystick::counters, thread-safe), for telemetry_stats; empty: zeros.
  std::function<RemoteJoystickCounters()> remote_teaching_counters;
};

struct BridgeStatus {
  std::uint64_t starts = 0;  ///< children started
  std::uint64_t exits = 0;   ///< children that ended while the bridge ran (exit or signal)
  int last_exit_signal = 0;  ///< the signal that ended the last one, 0 when it exited
  int last_exit_code = 0;    ///< its exit code when it exited
  pid_t pid = 0;             ///< the running child, 0 between two
};

class TelemetryBridge {
 public:
  /// Creates the shared rings and starts the child and its supervisor. Throws std::runtime_error when the child
  /// cannot be started, or ends or is not ready within start_timeout_s (a bad DDS config: its message is on stderr).
  explicit TelemetryBridge(const BridgeParameters& parameters);
  /// Stops the supervisor, then the child (SIGTERM: it writes what is queued and the final stats; SIGKILL after 5 s).
  ~TelemetryBridge();
  TelemetryBridge(const TelemetryBridge&) = delete;
  TelemetryBridge& operator=(const TelemetryBridge&) = delete;

  /// Control thread: where to push.
  TelemetryRings& rings() { return shared_.rings(); }
  const TelemetryRings& rings() const { return shared_.rings(); }
  /// Any thread.
  BridgeStatus status() const;
  /// Whether the first start found a subscriber on every topic within wait_for_subscribers_s.
  bool subscribers_found() const { return shared_.subscribers_found(); }

 private:
  pid_t spawn(double wait_for_subscribers_s);
  void supervise();
  /// Reaps the child if it ended; true then.
  bool reap(pid_t pid);

  BridgeParameters parameters_;
  SharedTelemetryRings shared_;
  mutable std::mutex status_mutex_;
  BridgeStatus status_;  ///< guarded by status_mutex_
  std::atomic<bool> stop_{false};
  std::thread supervisor_;
};

/// The leash_telemetry_bridge beside the running program (its directory, from /proc/self/exe): installed, both are
/// in /usr/bin; in the build tree, the bridge is built beside leash_runtime.
std::string bridge_program_beside();

}  // namespace leash::telemetry
