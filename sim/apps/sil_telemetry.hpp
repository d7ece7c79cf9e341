#pragma once
// leash_sil --telemetry: publishes every control step of the scenario (model state, sensors, command, true pose)
// and the learning events over DDS, through host/telemetry's non-blocking publisher.

#include "host/telemetry/controller_adapter.hpp"
#include "host/telemetry/telemetry_publisher.hpp"
#include "sim/runner/step_observer.hpp"

namespace leash::sim {

struct SilTelemetryParameters {
  telemetry::PublisherParameters publisher;
  /// Wait for room in the publisher's ring instead of dropping a sample. The simulator owns its clock, so waiting
  /// changes only the wall time, and a recording of the run then holds every step (leash_plot --recording). Off
  /// at real time, where the run must keep pace as a robot would.
  bool lossless = true;
  /// Before the first step, wait up to this long for a subscriber on every topic, so that a recorder started
  /// with the run misses none of it (0: start at once). Starting without one is not an error.
  double wait_for_subscribers_s = 0.0;
};

class SilTelemetry final : public StepObserver {
 public:
  /// Throws std::runtime_error when DDS cannot be set up.
  explicit SilTelemetry(const SilTelemetryParameters& parameters);

  void on_step(const Simulation& simulation) override;
  const telemetry::TelemetryPublisher& publisher() const { return publisher_; }
  /// Whether every topic had a subscriber before the run started (always false without a wait).
  bool subscribers_found() const { return subscribers_found_; }

 private:
  SilTelemetryParameters parameters_;
  telemetry::TelemetryPublisher publisher_;
  telemetry::EventDetector events_;
  telemetry::StreamSample sample_;
  bool subscribers_found_ = false;
};

}  // namespace leash::sim
