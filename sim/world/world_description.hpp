#pragma once
// What a world file describes: a rectangular room whose walls carry pictures, coloured blocks standing in it, and
// where the robot starts. Plain data: sim/world/world_file.hpp reads it from YAML, the physics and the camera
// build on it. Frame: x east, y north, z up, metres; angles counter-clockwise from +x, which is also the simulated
// compass's reference: a heading of 0 faces +x.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/geometry/floor_point.hpp"

namespace leash::sim {

struct RgbColour {
  std::uint8_t red = 255;
  std::uint8_t green = 255;
  std::uint8_t blue = 255;
};

/// The four walls, seen from inside the room. A position "along" a wall runs from its left end to its right end
/// as seen by someone facing it from inside.
enum class Wall : std::uint8_t { south = 0, east = 1, north = 2, west = 3 };

/// A gray picture hung on a wall: generated from `seed` (abstract shapes), or read from a binary PGM file.
struct WallPicture {
  Wall wall = Wall::north;
  float along_m = 0.0F;     ///< left edge, from the wall's left end
  float width_m = 1.0F;
  float bottom_m = 0.2F;    ///< lower edge above the floor
  float height_m = 0.8F;
  std::uint64_t seed = 1;   ///< used when image_file is empty
  std::string image_file;   ///< a binary PGM (P5); in the file relative to its folder, once loaded a usable path
};

struct Block {
  std::string name;          ///< "P", "A", "B": the places a task refers to
  RgbColour colour;
  float x_m = 0.0F;          ///< centre
  float y_m = 0.0F;
  float size_x_m = 0.3F;     ///< extent along x before yaw
  float size_y_m = 0.3F;
  float height_m = 0.4F;
  float yaw_rad = 0.0F;
  /// The share of rounds the block stands in the room: 1, always; below 1, an obstacle that a task's rounds find
  /// there or not, drawn per round from the run's seed (sim/runner/sil_scenario.hpp).
  float presence = 1.0F;
  bool occasional() const { return presence < 1.0F; }
};

struct RobotStart {
  float x_m = 0.0F;
  float y_m = 0.0F;
  float heading_rad = 0.0F;
};

/// The way a teacher drives from one block to another: through the via points in order, then to the block. A task
/// without a route for a leg heads straight for the block. Routes let a teacher keep a way out apart from the way
/// back, as a human teacher would: a corridor driven both ways asks the robot for a context at every place of it.
struct TeachingRoute {
  std::string from;  ///< a block name
  std::string to;    ///< a block name
  std::vector<FloorPoint> via;
};

/// The route from block `from` to block `to` among `routes`, or nullptr.
inline const TeachingRoute* find_route(const std::vector<TeachingRoute>& routes, const std::string& from,
                                       const std::string& to) {
  for (const TeachingRoute& candidate : routes) {
    if (candidate.from == from && candidate.to == to) return &candidate;
  }
  return nullptr;
}

struct WorldDescription {
  float room_width_m = 6.0F;    ///< x from 0 to width
  float room_depth_m = 6.0F;    ///< y from 0 to depth
  float wall_height_m = 1.5F;
  std::uint8_t wall_gray = 150;   ///< bare wall between pictures
  std::uint8_t floor_gray = 90;
  std::uint8_t ceiling_gray = 200;
  std::vector<WallPicture> pictures;
  std::vector<Block> blocks;
  RobotStart start;
  std::vector<TeachingRoute> routes;

  /// The block called `name`, or nullptr.
  const Block* block(const std::string& name) const {
    for (const Block& candidate : blocks) {
      if (candidate.name == name) return &candidate;
    }
    return nullptr;
  }
  /// Whether any block stands in some rounds only (Block::occasional).
  bool has_occasional_blocks() const {
    for (const Block& candidate : blocks) {
      if (candidate.occasional()) return true;
    }
    return false;
  }

  /// Room for the robot at (x, y): at least `wall_clearance_m` inside the walls and `block_clearance_m` from
  /// every block's centre.
  bool free_spot(float x_m, float y_m, float wall_clearance_m, float block_clearance_m) const {
    if (x_m < wall_clearance_m || y_m < wall_clearance_m || x_m > room_width_m - wall_clearance_m ||
        y_m > room_depth_m - wall_clearance_m) {
      return false;
    }
    for (const Block& candidate : blocks) {
      if (std::hypot(candidate.x_m - x_m, candidate.y_m - y_m) < block_clearance_m) return false;
    }
    return true;
  }

  /// The route from block `from` to block `to`, or nullptr.
  const TeachingRoute* route(const std::string& from, const std::string& to) const {
    return find_route(routes, from, to);
  }
};

}  // namespace leash::sim
