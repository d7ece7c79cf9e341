#pragma once
// The memory the control process shares with its DDS process (telemetry_bridge.hpp): the TelemetryRings the
// control thread fills and the DDS process drains, remote teaching's RemoteJoyChannel the other way, and the DDS
// process's heartbeat. The control process creates it (a memfd, sealed at its size) and the DDS process attaches
// the descriptor it inherits. A header says what the memory holds, so a DDS process from another build, whose
// layout differs, is refused rather than reading it wrong.

#include <atomic>
#include <cstdint>

#include "host/telemetry/remote_joy_channel.hpp"
#include "host/telemetry/telemetry_rings.hpp"

namespace leash::telemetry {

class SharedTelemetryRings {
 public:
  /// New shared memory with empty rings; its descriptor is close-on-exec (a child gets it by dup2, as
  /// TelemetryBridge does). Throws std::runtime_error with the system's reason.
  static SharedTelemetryRings create();
  /// Maps the memory behind `fd`, made by create() in another process. Throws std::runtime_error when it is not
  /// that (size, magic, layout).
  static SharedTelemetryRings attach(int fd);

  ~SharedTelemetryRings();
  SharedTelemetryRings(SharedTelemetryRings&& other) noexcept;
  SharedTelemetryRings& operator=(SharedTelemetryRings&&) = delete;
  SharedTelemetryRings(const SharedTelemetryRings&) = delete;
  SharedTelemetryRings& operator=(const SharedTelemetryRings&) = delete;

  TelemetryRings& rings();
  const TelemetryRings& rings() const;
  RemoteJoyChannel& remote_joy();
  int fd() const { return fd_; }
  /// The writer process says it has its DDS writers (once per start), and whether every topic had a subscriber
  /// when it was asked to wait for them; the control process waits for it.
  void mark_writer_ready(bool subscribers_found);
  std::uint64_t writer_starts() const;
  bool subscribers_found() const;
  /// The DDS process says it is still working (its publisher thread went round since the last beat); the
  /// control process, seeing no beat for a while, takes it for hung.
  void beat();
  std::uint64_t heartbeats() const;

 private:
  struct Layout;
  SharedTelemetryRings(int fd, Layout* layout) : fd_(fd), layout_(layout) {}
  int fd_ = -1;
  Layout* layout_ = nullptr;
};

}  // namespace leash::telemetry
