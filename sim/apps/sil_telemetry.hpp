#pragma once
// leash_sil --telemetry: publishes every control step of the scenario (model state, sensors, command, true pose)
// and the learning events over DDS, from the same DDS process of its own as the runtime's
// (host/telemetry/telemetry_bridge.hpp): the simulation pushes into the shared rings, leash_telemetry_bridge writes.

#include "host/telemetry/controller_adapter.hpp"
#include "host/telemetry/telemetry_bridge.hpp"
#include "sim/runner/step_observer.hpp"

namespace leash::sim {

struct SilTelemetryParameters {
  telemetry::ParticipantParameters participant;
  /// Wait for room in the ring instead of dropping a sample. The simulator owns its clock, so waiting changes only
  /// the wall time, and a recording of the run then holds every step (leash_plot --recording). Off at real time,
  /// where the run must keep pace as a robot would.
  bool lossless = true;
  /// Before the first step, wait up to this long for a subscriber on every topic, so that a recorder started
  /// with the run misses none of it (0: start at once). Starting without one is not an error.
  double wait_for_subscribers_s = 0.0;
};

class SilTelemetry final : public StepObserver {
 public:
  /// Throws std::runtime_error when the DDS process cannot be started or cannot set DDS up.
  explicit SilTelemetry(const SilTelemetryParameters& parameters);

  void on_step(const Simulation& simulation) override;
  /// Queued and dropped so far.
  telemetry::PublisherStats counts() const { return bridge_.rings().counts(); }
  /// Whether every topic had a subscriber before the run started (always false without a wait).
  bool subscribers_found() const { return bridge_.subscribers_found(); }
  /// The DDS process's starts and exits.
  telemetry::BridgeStatus process_status() const { return bridge_.status(); }

 private:
  SilTelemetryParameters parameters_;
  telemetry::TelemetryBridge bridge_;
  telemetry::EventDetector events_;
  telemetry::StreamSample sample_;
};

}  // namespace leash::sim
