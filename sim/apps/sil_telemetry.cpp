#include "sim/apps/sil_telemetry.hpp"

namespace leash::sim {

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
  publisher_.publish(sample_);
}

}  // namespace leash::sim
