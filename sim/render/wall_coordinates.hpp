#pragma once
// The walls' inner faces, the planes x = 0, x = room width, y = 0, y = room depth: where a ray from inside meets
// one, and where on it a point lies in the coordinates world files place pictures with
// (sim/world/world_description.hpp): "along" runs from the wall's left end to its right end as seen by someone
// facing the wall from inside the room.

#include "sim/world/world_description.hpp"

namespace leash::sim {

/// Distance along `wall`, from its left end, of the floor point (x_m, y_m) on or near its inner face.
///   south (y = 0, facing -y):     along = room width - x     (the left end is the east corner)
///   east  (x = width, facing +x): along = room depth - y     (the left end is the north corner)
///   north (y = depth, facing +y): along = x                  (the left end is the west corner)
///   west  (x = 0, facing -x):     along = y                  (the left end is the south corner)
float along_wall_m(const WorldDescription& world, Wall wall, float x_m, float y_m);

/// Distance from (x_m, y_m) along the unit horizontal direction (direction_x, direction_y) to the plane of
/// `wall`'s inner face; infinity when the ray runs parallel to the wall or away from it.
float distance_to_wall_m(const WorldDescription& world, Wall wall, float x_m, float y_m, float direction_x,
                         float direction_y);

}  // namespace leash::sim
