#pragma once
// Measurements on a taught network, each in fresh simulations that start from a chosen pose with the learned
// network loaded and no teacher: the paper's Fig. 7 (attraction basins: where the robot goes from a grid of start
// positions, per gripper state), the place field of one place cell (its raw activity against the distance from
// the spot where it was learned), and its heading response (its raw activity at that spot against the robot's
// heading there). The raw activity measured is the cell's recognition of one panorama, not PC^R integrated over
// the sweeps (navigator.hpp): the place field is a property of the view.

#include <array>
#include <vector>

#include "sim/runner/sil_scenario.hpp"

namespace leash::sim {

struct BasinParameters {
  int columns = 4;            ///< start positions on a columns x rows grid over the room
  int rows = 4;
  float margin_m = 0.7F;      ///< grid inset from the walls
  float block_clearance_m = 0.45F;  ///< starts closer than this to a block's centre are skipped
  double duration_s = 60.0;   ///< how long each trajectory runs
  double sample_period_s = 0.5;
};

/// One set of trajectories per gripper state, indexed by GripperWidthClass (open, small, big).
using BasinMaps = std::array<std::vector<std::vector<FloorPoint>>, 3>;

BasinMaps trace_attraction_basins(const WorldDescription& world, const SimulationParameters& simulation,
                                  const Network<DefaultCapacity>& learned, const BasinParameters& parameters = {});

struct PlaceFieldParameters {
  float max_distance_m = 2.0F;
  float step_m = 0.1F;
  int directions = 8;          ///< averaged around the learned spot
  double settle_s = 4.0;       ///< standing still this long gives at least one full pan sweep
};

struct PlaceField {
  int cell = kNone;
  std::vector<float> distance_m;
  std::vector<float> activity;    ///< mean raw activity (one panorama) over the directions that fit in the room
  float half_max_radius_m = 0.0F; ///< where the mean activity first falls below half its value at the spot
};

PlaceField measure_place_field(const WorldDescription& world, const SimulationParameters& simulation,
                               const Network<DefaultCapacity>& learned, int cell, const Pose2D& spot,
                               const PlaceFieldParameters& parameters = {});

/// Raw activity (one panorama) of `cell` with the robot standing at `spot` facing each of `directions` headings,
/// evenly spaced from spot.heading_rad; each reading after `settle_s` of standing still (at least one full pan sweep).
std::vector<float> measure_heading_response(const WorldDescription& world, const SimulationParameters& simulation,
                                            const Network<DefaultCapacity>& learned, int cell, const Pose2D& spot,
                                            int directions = 12, double settle_s = 4.0);

}  // namespace leash::sim
