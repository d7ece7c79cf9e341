#include "sim/runner/probes.hpp"

#include <cmath>
#include <memory>

#include "firmware/common/angles.hpp"

namespace leash::sim {

namespace {

/// The recognition by `cell` of the last panorama of a robot standing still at `pose` for `settle_s`: what the place
/// cell answers to one view there, not PC^R integrated over the sweeps (navigator.hpp).
float standing_activity(const WorldDescription& world, const SimulationParameters& simulation,
                        const Network<DefaultCapacity>& learned, int cell, const Pose2D& pose, double settle_s) {
  auto probe = simulation_at(world, simulation, learned, pose);
  probe->hold_wheels(true);
  while (probe->time_s() < settle_s) probe->step();
  return probe->controller().navigator().recognition()[static_cast<std::size_t>(cell)];
}

/// Follows which block a basin trajectory arrives at first (BasinTrajectory::first_block).
class FirstArrival {
 public:
  FirstArrival(const WorldDescription& world, float reach_m, const FloorPoint& start)
      : world_(world), reach_m_(reach_m) {
    for (const Block& block : world.blocks) left_.push_back(!within_reach(block, start));
  }

  /// The robot is at `point`: records the first block it arrives at, once it has left that block's reach.
  void observe(const FloorPoint& point) {
    if (!first_.empty()) return;
    for (std::size_t b = 0; b < world_.blocks.size(); ++b) {
      const bool near = within_reach(world_.blocks[b], point);
      if (near && left_[b]) {
        first_ = world_.blocks[b].name;
        return;
      }
      if (!near) left_[b] = true;
    }
  }

  const std::string& first_block() const { return first_; }

 private:
  bool within_reach(const Block& block, const FloorPoint& point) const {
    return std::hypot(block.x_m - point.x_m, block.y_m - point.y_m) < reach_m_;
  }

  const WorldDescription& world_;
  float reach_m_;
  std::vector<bool> left_;  ///< per block: the robot has been out of its reach
  std::string first_;
};

}  // namespace

BasinCoverage basin_coverage(const BasinMap& map) {
  BasinCoverage coverage;
  for (const BasinTrajectory& trajectory : map.trajectories) coverage.reached += trajectory.reached_target ? 1U : 0U;
  coverage.starts = map.trajectories.size();
  if (!map.target_block.empty() && coverage.starts > 0) {
    coverage.share = static_cast<float>(coverage.reached) / static_cast<float>(coverage.starts);
  }
  return coverage;
}

BasinCoverage basin_coverage(const BasinMaps& maps) {
  BasinCoverage coverage;
  bool every_map_has_a_target = true;
  for (const BasinMap& map : maps) {
    const BasinCoverage one = basin_coverage(map);
    coverage.reached += one.reached;
    coverage.starts += one.starts;
    every_map_has_a_target = every_map_has_a_target && !map.target_block.empty();
  }
  if (every_map_has_a_target && coverage.starts > 0) {
    coverage.share = static_cast<float>(coverage.reached) / static_cast<float>(coverage.starts);
  }
  return coverage;
}

BasinMaps trace_attraction_basins(const WorldDescription& world, const SimulationParameters& simulation,
                                  const Network<DefaultCapacity>& learned, const BasinParameters& parameters) {
  BasinMaps maps;
  constexpr std::array<GripperAction, 3> kGrip{GripperAction::open, GripperAction::close_small, GripperAction::close_big};
  for (std::size_t state = 0; state < kGrip.size(); ++state) {
    maps[state].target_block = parameters.target_blocks[state];
    for (int row = 0; row < parameters.rows; ++row) {
      for (int column = 0; column < parameters.columns; ++column) {
        const float fx = parameters.columns > 1 ? static_cast<float>(column) / static_cast<float>(parameters.columns - 1) : 0.5F;
        const float fy = parameters.rows > 1 ? static_cast<float>(row) / static_cast<float>(parameters.rows - 1) : 0.5F;
        const float x_m = parameters.margin_m + fx * (world.room_width_m - 2.0F * parameters.margin_m);
        const float y_m = parameters.margin_m + fy * (world.room_depth_m - 2.0F * parameters.margin_m);
        if (!world.free_spot(x_m, y_m, parameters.margin_m * 0.5F, parameters.block_clearance_m)) continue;
        // Facing the room's centre, so every start sees the same kind of view.
        const float heading_rad =
            wrap_to_two_pi(std::atan2(world.room_depth_m / 2.0F - y_m, world.room_width_m / 2.0F - x_m));
        auto probe = simulation_at(world, simulation, learned, {x_m, y_m, heading_rad});
        BasinTrajectory trajectory;
        FirstArrival arrival(world, parameters.reach_m, {x_m, y_m});
        double next_sample_s = 0.0;
        bool first = true;
        while (probe->time_s() < parameters.duration_s && arrival.first_block().empty()) {
          probe->set_joystick(0.0F, first ? kGrip[state] : GripperAction::hold_current);
          first = false;
          probe->step();
          const FloorPoint at{probe->pose().x_m, probe->pose().y_m};
          arrival.observe(at);
          // The arrival is drawn too, so the trajectory ends at the block it reached.
          if (probe->time_s() >= next_sample_s || !arrival.first_block().empty()) {
            next_sample_s += parameters.sample_period_s;
            trajectory.points.push_back(at);
          }
        }
        trajectory.first_block = arrival.first_block();
        const std::string& target = maps[state].target_block;
        trajectory.reached_target = !target.empty() && trajectory.first_block == target;
        maps[state].trajectories.push_back(std::move(trajectory));
      }
    }
  }
  return maps;
}

PlaceField measure_place_field(const WorldDescription& world, const SimulationParameters& simulation,
                               const Network<DefaultCapacity>& learned, int cell, const Pose2D& spot,
                               const PlaceFieldParameters& parameters) {
  PlaceField field;
  field.cell = cell;
  const float robot_clearance_m = simulation.devices.robot.body_radius_m + 0.05F;
  for (float distance_m = 0.0F; distance_m <= parameters.max_distance_m + 1e-4F; distance_m += parameters.step_m) {
    float sum = 0.0F;
    int samples = 0;
    const int directions = distance_m == 0.0F ? 1 : parameters.directions;
    for (int direction = 0; direction < directions; ++direction) {
      const float bearing_rad = kTwoPi * static_cast<float>(direction) / static_cast<float>(directions);
      const float x_m = spot.x_m + distance_m * std::cos(bearing_rad);
      const float y_m = spot.y_m + distance_m * std::sin(bearing_rad);
      if (!world.free_spot(x_m, y_m, robot_clearance_m, 0.35F)) continue;
      sum += standing_activity(world, simulation, learned, cell, {x_m, y_m, spot.heading_rad}, parameters.settle_s);
      ++samples;
    }
    if (samples == 0) continue;
    field.distance_m.push_back(distance_m);
    field.activity.push_back(sum / static_cast<float>(samples));
  }
  if (!field.activity.empty()) {
    const float half = field.activity.front() / 2.0F;
    field.half_max_radius_m = field.distance_m.back();
    for (std::size_t k = 1; k < field.activity.size(); ++k) {
      if (field.activity[k] < half) {
        // Linear interpolation between the last sample above half and the first below.
        const float a = field.activity[k - 1];
        const float b = field.activity[k];
        const float t = a > b ? (a - half) / (a - b) : 0.0F;
        field.half_max_radius_m = field.distance_m[k - 1] + t * (field.distance_m[k] - field.distance_m[k - 1]);
        break;
      }
    }
  }
  return field;
}

std::vector<float> measure_heading_response(const WorldDescription& world, const SimulationParameters& simulation,
                                            const Network<DefaultCapacity>& learned, int cell, const Pose2D& spot,
                                            int directions, double settle_s) {
  std::vector<float> activity;
  for (int k = 0; k < directions; ++k) {
    const float heading_rad = wrap_to_two_pi(spot.heading_rad + kTwoPi * static_cast<float>(k) / static_cast<float>(directions));
    activity.push_back(standing_activity(world, simulation, learned, cell, {spot.x_m, spot.y_m, heading_rad}, settle_s));
  }
  return activity;
}

}  // namespace leash::sim
