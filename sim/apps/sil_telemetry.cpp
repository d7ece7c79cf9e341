#include "sim/apps/sil_telemetry.hpp"

#include <chrono>
#include <thread>

namespace leash::sim {

namespace {

/// How long a lossless step waits for the publisher thread at most: it drains every 2 ms, so only a stuck DDS
/// write takes this long, and the sample is then dropped (and counted) rather than the run hung.
constexpr double kMaxRoomWait_s = 1.0;

}  // namespace

SilTelemetry::SilTelemetry(const SilTelemetryParameters& parameters)
    : parameters_(parameters), publisher_(parameters.publisher) {
  subscribers_found_ = parameters.wait_for_subscribers_s > 0.0 &&
                       publisher_.wait_for_subscribers(parameters.wait_for_subscribers_s);
}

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
  for (std::size_t i = 0; i < events.count; ++i) publisher_.publish(events.events[i]);
  if (parameters_.lossless && publisher_.streams_full()) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kMaxRoomWait_s);
    while (publisher_.streams_full() && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  publisher_.publish(sample_);
}

}  // namespace leash::sim
