#pragma once
// Where a block stands on the floor: its footprint, a rectangle rotated by its yaw. Used to check a world (blocks
// inside the room, apart from each other and from the robot's start) and by anything that needs the corners.

#include <array>

#include "sim/geometry/floor_point.hpp"
#include "sim/world/world_description.hpp"

namespace leash::sim {

/// Footprints closer than this count as touching, not overlapping: a block placed flush against another, or
/// against a wall, must not be rejected for float rounding.
inline constexpr float kContactToleranceM = 1e-4F;

/// The four corners, counter-clockwise.
std::array<FloorPoint, 4> footprint_corners(const Block& block);

/// Whether the two footprints share more than a boundary (separating-axis test on the rectangles' edge normals).
bool footprints_overlap(const Block& first, const Block& second);

/// Whether the footprint reaches inside the disk of `radius_m` around `centre`.
bool footprint_meets_disk(const Block& block, FloorPoint centre, float radius_m);

}  // namespace leash::sim
