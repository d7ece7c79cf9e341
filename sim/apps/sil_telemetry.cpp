#include "sim/apps/sil_telemetry.hpp"

#include <unistd.h>

#include <chrono>
#include <thread>

namespace leash::sim {

namespace {

/// How long a lossless step waits for the DDS process at most: it drains every 2 ms, so only a stuck DDS write or
/// a restart takes this long, and the sample is then dropped (and counted) rather than the run hung.
constexpr double kMaxRoomWait_s = 1.0;

/// leash_sil is not installed: the DDS process is the build tree's (LEASH_TELEMETRY_BRIDGE), unless one stands
/// beside leash_sil.
telemetry::BridgeParameters bridge_parameters(const SilTelemetryParameters& parameters) {
  telemetry::BridgeParameters bridge;
  bridge.program = telemetry::bridge_program_beside();
  if (::access(bridge.program.c_str(), X_OK) != 0) bridge.program = LEASH_TELEMETRY_BRIDGE;
  bridge.participant = parameters.participant;
  bridge.wait_for_subscribers_s = parameters.wait_for_subscribers_s;
  return bridge;
}

}  // namespace

SilTelemetry::SilTelemetry(const SilTelemetryParameters& parameters)
    : parameters_(parameters), bridge_(bridge_parameters(parameters)) {}

void SilTelemetry::on_step(const Simulation& simulation) {
  // One sample per control step: 20 Hz of simulated time (real time with --realtime).
  const auto& navigator = simulation.controller().navigator();
  telemetry::fill_stream_sample(navigator, simulation.snapshot(), simulation.command(),
                                simulation.parameters().controller.drive, sample_);
  const Pose2D pose = simulation.pose();
  sample_.has_true_pose = true;
  sample_.true_x_m = pose.x_m;
  sample_.true_y_m = pose.y_m;
  sample_.true_heading_rad = pose.heading_rad;
  const telemetry::StepEvents events = events_.detect(navigator.state());
  telemetry::TelemetryRings& rings = bridge_.rings();
  for (std::size_t i = 0; i < events.count; ++i) rings.push(events.events[i]);
  if (parameters_.lossless && rings.streams_full()) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kMaxRoomWait_s);
    while (rings.streams_full() && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  rings.push(sample_);
}

}  // namespace leash::sim
