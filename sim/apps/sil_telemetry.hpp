#pragma once
// leash_sil --telemetry: publishes every control step of the scenario (model state, sensors, command, true pose)
// and the learning events over DDS, through host/telemetry's non-blocking publisher.

#include "host/telemetry/controller_adapter.hpp"
#include "host/telemetry/telemetry_publisher.hpp"
#include "sim/runner/step_observer.hpp"

namespace leash::sim {

class SilTelemetry final : public StepObserver {
 public:
  /// Throws std::runtime_error when DDS cannot be set up.
  explicit SilTelemetry(const telemetry::PublisherParameters& parameters) : publisher_(parameters) {}

  void on_step(const Simulation& simulation) override;
  const telemetry::TelemetryPublisher& publisher() const { return publisher_; }

 private:
  telemetry::TelemetryPublisher publisher_;
  telemetry::EventDetector events_;
  telemetry::StreamSample sample_;
};

}  // namespace leash::sim
