#pragma once
// From the controller's own types (NavigatorState, ControllerCommand, SensorSnapshot) to the telemetry's
// fixed-size samples, and the events one step's state implies. Runs on the control thread: no allocation.

#include <array>
#include <cstddef>
#include <span>

#include "firmware/control/drive_kinematics.hpp"
#include "firmware/control/navigator.hpp"
#include "firmware/io/command.hpp"
#include "firmware/io/snapshot.hpp"
#include "host/telemetry/telemetry_snapshot.hpp"

namespace leash::telemetry {

/// Fills `out` with the model state, the sensors and the command of one step. `activities` are PC^R of the
/// `place_cell_count` recruited cells (more than kMaxPlaceCells are cut). The true pose is left unset.
void fill_stream_sample(const NavigatorState& state, std::span<const float> activities, std::size_t place_cell_count,
                        const SensorSnapshot& snapshot, const ControllerCommand& command, const DriveGeometry& drive,
                        StreamSample& out);

template <class Capacity>
void fill_stream_sample(const Navigator<Capacity>& navigator, const SensorSnapshot& snapshot,
                        const ControllerCommand& command, const DriveGeometry& drive, StreamSample& out) {
  fill_stream_sample(navigator.state(), navigator.raw_activities(), navigator.network().place_cells.size(), snapshot,
                     command, drive, out);
}

/// The events of one step: at most one of each kind.
struct StepEvents {
  std::array<TelemetryEvent, 4> events{};
  std::size_t count = 0;
};

/// Turns successive navigator states into events: a couple recruited, a context recruited, a correction phase
/// (a teacher interaction) started or ended. A state seen twice (no navigator step ran, e.g. a safety stop) gives
/// no event.
class EventDetector {
 public:
  StepEvents detect(const NavigatorState& state);

 private:
  bool seen_any_ = false;
  double last_time_s_ = 0.0;
  bool interaction_ = false;
  std::uint32_t phases_ = 0;
};

}  // namespace leash::telemetry
