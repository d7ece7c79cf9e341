#pragma once
// Measurements on a taught network, each in fresh simulations that start from a chosen pose with the learned
// network loaded and no teacher: the paper's Fig. 7 (attraction basins: where the robot goes from a grid of start
// positions, per gripper state, and how many of those starts reach the block the task wants), the place field of one place cell (its raw activity against the distance from
// the spot where it was learned), and its heading response (its raw activity at that spot against the robot's
// heading there). The raw activity measured is the cell's recognition of one panorama, not PC^R integrated over
// the sweeps (navigator.hpp): the place field is a property of the view.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "sim/runner/sil_scenario.hpp"

namespace leash::sim {

struct BasinParameters {
  int columns = 4;            ///< start positions on a columns x rows grid over the room
  int rows = 4;
  float margin_m = 0.7F;      ///< grid inset from the walls
  float block_clearance_m = 0.45F;  ///< starts closer than this to a block's centre are skipped
  /// How long each trajectory runs at most: it ends at the first block it arrives at, the only one that counts.
  double duration_s = 60.0;
  double sample_period_s = 0.5;
  /// A block is reached when the robot's centre comes this close to the block's centre. The robot stops in front
  /// of a block at about 0.47 m (pick_and_place_task.hpp), so 0.6 m is "arrived at it", not "passed near it".
  float reach_m = 0.6F;
  /// The block each gripper state should lead to (open, small, big): the pick-and-place task's P, A and B. Empty
  /// names (the circuit, which has no goal block) give trajectories without a coverage.
  std::array<std::string, 3> target_blocks{"P", "A", "B"};
};

/// One start of the grid: where the robot went, and the first block it arrived at.
struct BasinTrajectory {
  std::vector<FloorPoint> points;  ///< sampled every sample_period_s from the start
  /// The first block reached (BasinParameters::reach_m), or empty. A start within reach of a block counts that
  /// block only once the robot has left its reach and come back: standing next to it is not going to it.
  std::string first_block;
  bool reached_target = false;     ///< first_block is the gripper state's target block
};

/// The trajectories of one gripper state and the block they should reach.
struct BasinMap {
  std::string target_block;        ///< empty: no goal, no coverage
  std::vector<BasinTrajectory> trajectories;
};

/// One map per gripper state, indexed by GripperWidthClass (open, small, big).
using BasinMaps = std::array<BasinMap, 3>;

/// How many starts of a map, or of the three maps together, first reached their target block.
struct BasinCoverage {
  std::size_t reached = 0;
  std::size_t starts = 0;
  /// reached / starts; nullopt without a start or when a map has no target block.
  std::optional<float> share;
};
BasinCoverage basin_coverage(const BasinMap& map);
BasinCoverage basin_coverage(const BasinMaps& maps);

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
