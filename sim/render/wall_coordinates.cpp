#include "sim/render/wall_coordinates.hpp"

#include <limits>

namespace leash::sim {

float along_wall_m(const WorldDescription& world, Wall wall, float x_m, float y_m) {
  switch (wall) {
    case Wall::south: return world.room_width_m - x_m;
    case Wall::east: return world.room_depth_m - y_m;
    case Wall::north: return x_m;
    case Wall::west: return y_m;
  }
  return 0.0F;  // unreachable: every Wall is handled above
}

float distance_to_wall_m(const WorldDescription& world, Wall wall, float x_m, float y_m, float direction_x,
                         float direction_y) {
  // The gap to the face, and the ray's speed toward it.
  float gap_m = 0.0F;
  float closing = 0.0F;
  switch (wall) {
    case Wall::south: gap_m = y_m; closing = -direction_y; break;
    case Wall::east: gap_m = world.room_width_m - x_m; closing = direction_x; break;
    case Wall::north: gap_m = world.room_depth_m - y_m; closing = direction_y; break;
    case Wall::west: gap_m = x_m; closing = -direction_x; break;
  }
  return closing > 0.0F ? gap_m / closing : std::numeric_limits<float>::infinity();
}

}  // namespace leash::sim
