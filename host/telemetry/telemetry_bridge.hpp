#pragma once
// DDS out of the control process (docs/telemetry.md, "DDS in a process of its own"). Anchor: PX4 keeps DDS out of
// its flight loop, behind the uXRCE-DDS agent. leash_telemetry_bridge, a child process, holds every DDS entity
// the robot has: the telemetry writers and remote teaching's reader. They meet the control thread in shared
// memory (shared_telemetry_rings.hpp): the control thread pushes telemetry into rings, a copy and two atomic
// stores as in process, and reads remote teaching's newest command from a RemoteJoyChannel.
//
// A supervisor thread here starts the child again whenever it exits, is killed, or hangs (its heartbeat in the
// shared memory stops for hang_after_s: a stopped process, or one stuck in DDS). While it is down the rings fill
// and the pushes that find them full are counted as drops, which the next child publishes in telemetry_stats: the
// samples lost; and remote teaching's channel says no reader is there, so the joystick reads fault and, while
// teaching, the safety supervisor holds the robot as for a teacher lost. A fault in Cyclone (a peer's malformed
// type, a bug) costs telemetry and teaching a moment, never the loop.

#include <sys/types.h>

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "host/telemetry/dds_participant.hpp"
#include "host/telemetry/shared_telemetry_rings.hpp"

namespace leash::telemetry {

/// Remote teaching's reader in the DDS process (docs/telemetry.md, "Remote teaching").
struct RemoteTeachingLink {
  /// The robot's credentials (make-credentials.sh's directory); empty: no remote teaching.
  std::string credentials_dir;
  /// Its own domain: Cyclone opens a domain once per process, with one security configuration, so it cannot be
  /// telemetry's.
  std::uint32_t domain_id = 0;
  std::string config_file;  ///< Cyclone config; empty: CYCLONEDDS_URI or Cyclone's defaults
};

struct BridgeParameters {
  /// The leash_telemetry_bridge program (bridge_program_beside() finds the one installed with the caller).
  std::string program;
  /// Publish telemetry, on `participant` (security unset: plain). False: the DDS process only reads remote teaching.
  bool telemetry = true;
  ParticipantParameters participant;
  RemoteTeachingLink remote_teaching;
  /// The first start must have its DDS writers within this (plus the wait below), or the constructor fails with
  /// the child's exit.
  double start_timeout_s = 10.0;
  /// The first start waits up to this long for a subscriber on every topic before the constructor returns (0: none).
  double wait_for_subscribers_s = 0.0;
  /// A child that died is started again after this (a child that cannot start at all is not spun on).
  double restart_delay_s = 0.2;
  /// A ready child whose heartbeat (every 20 ms) has not moved for this long is hung: killed and started again.
  /// A child not ready within start_timeout_s of a restart is too.
  double hang_after_s = 1.0;
  /// How often the supervisor looks at the child.
  double monitor_period_s = 0.02;
};

struct BridgeStatus {
  std::uint64_t starts = 0;  ///< children started
  std::uint64_t exits = 0;   ///< children that ended while the bridge ran (exit or signal, hangs included)
  std::uint64_t hangs = 0;   ///< of those: killed by the supervisor because they had stopped beating
  int last_exit_signal = 0;  ///< the signal that ended the last one, 0 when it exited
  int last_exit_code = 0;    ///< its exit code when it exited
  pid_t pid = 0;             ///< the running child, 0 between two
};

class TelemetryBridge {
 public:
  /// Creates the shared memory and starts the child and its supervisor. Throws std::runtime_error when there is
  /// nothing to run, remote teaching's credentials cannot be read (naming the file) or its domain is telemetry's,
  /// or the child cannot be started, or ends or is not ready within start_timeout_s (a bad DDS config: its message
  /// is on stderr).
  explicit TelemetryBridge(const BridgeParameters& parameters);
  /// Stops the supervisor, then the child (SIGTERM: it writes what is queued and the final stats; SIGKILL after 5 s).
  ~TelemetryBridge();
  TelemetryBridge(const TelemetryBridge&) = delete;
  TelemetryBridge& operator=(const TelemetryBridge&) = delete;

  /// Control thread: where to push.
  TelemetryRings& rings() { return shared_.rings(); }
  const TelemetryRings& rings() const { return shared_.rings(); }
  /// Control thread: remote teaching's commands (RemoteJoystick reads them), whose reader_up this supervisor
  /// clears when the child dies or hangs.
  RemoteJoyChannel& remote_joy() { return shared_.remote_joy(); }
  /// Any thread.
  BridgeStatus status() const;
  /// Whether the first start found a subscriber on every topic within wait_for_subscribers_s.
  bool subscribers_found() const { return shared_.subscribers_found(); }

 private:
  pid_t spawn(double wait_for_subscribers_s);
  void supervise();
  /// Reaps the child if it ended; true then.
  bool reap(pid_t pid);
  /// Kills a child that stopped beating.
  void kill_hung(pid_t pid);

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
