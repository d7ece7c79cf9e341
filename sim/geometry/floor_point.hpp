#pragma once
// A point on the floor of a world, in the world frame: x east, y north, metres.

namespace leash::sim {

struct FloorPoint {
  float x_m = 0.0F;
  float y_m = 0.0F;
};

}  // namespace leash::sim
