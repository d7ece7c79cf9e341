// Block footprints: corners, overlap of rotated rectangles, clearance around a point.

#include <catch2/catch.hpp>

#include <cmath>

#include "sim/world/block_footprint.hpp"

using namespace leash::sim;
using Catch::Matchers::WithinAbs;

namespace {

Block block_at(float x_m, float y_m, float yaw_deg, float size_x_m = 0.4F, float size_y_m = 0.2F) {
  Block block;
  block.x_m = x_m;
  block.y_m = y_m;
  block.size_x_m = size_x_m;
  block.size_y_m = size_y_m;
  block.yaw_rad = yaw_deg * 3.14159265F / 180.0F;
  return block;
}

}  // namespace

TEST_CASE("footprint corners follow the yaw, counter-clockwise") {
  const auto straight = footprint_corners(block_at(1.0F, 2.0F, 0.0F));
  CHECK_THAT(straight[0].x_m, WithinAbs(0.8, 1e-6));
  CHECK_THAT(straight[0].y_m, WithinAbs(1.9, 1e-6));
  CHECK_THAT(straight[2].x_m, WithinAbs(1.2, 1e-6));
  CHECK_THAT(straight[2].y_m, WithinAbs(2.1, 1e-6));
  // Turned a quarter left, the long side runs north: the first corner is now south-east of the centre.
  const auto turned = footprint_corners(block_at(1.0F, 2.0F, 90.0F));
  CHECK_THAT(turned[0].x_m, WithinAbs(1.1, 1e-6));
  CHECK_THAT(turned[0].y_m, WithinAbs(1.8, 1e-6));
  CHECK_THAT(turned[1].x_m, WithinAbs(1.1, 1e-6));
  CHECK_THAT(turned[1].y_m, WithinAbs(2.2, 1e-6));
}

TEST_CASE("rotated footprints overlap only when they really do") {
  const Block square = block_at(0.0F, 0.0F, 0.0F, 1.0F, 1.0F);
  CHECK(footprints_overlap(square, block_at(0.9F, 0.0F, 0.0F, 1.0F, 1.0F)));
  CHECK_FALSE(footprints_overlap(square, block_at(1.0F, 0.0F, 0.0F, 1.0F, 1.0F)));  // flush: touching
  // A diamond off the square's corner: their bounding boxes overlap, the shapes do not (the diamond's edge
  // normal separates them).
  const Block diamond = block_at(1.15F, 1.15F, 45.0F, 1.0F, 1.0F);
  CHECK_FALSE(footprints_overlap(square, diamond));
  CHECK_FALSE(footprints_overlap(diamond, square));
  CHECK(footprints_overlap(square, block_at(1.2F, 0.0F, 45.0F, 1.0F, 1.0F)));  // its corner pokes in
}

TEST_CASE("a footprint meets a disk when its nearest point is closer than the radius") {
  const Block block = block_at(0.0F, 0.0F, 0.0F);  // 0.4 x 0.2
  CHECK(footprint_meets_disk(block, {0.0F, 0.0F}, 0.01F));
  CHECK(footprint_meets_disk(block, {0.39F, 0.0F}, 0.2F));
  CHECK_FALSE(footprint_meets_disk(block, {0.41F, 0.0F}, 0.2F));
  CHECK_FALSE(footprint_meets_disk(block, {0.2F + 0.15F, 0.1F + 0.15F}, 0.2F));  // off the corner: 0.21 away
  CHECK(footprint_meets_disk(block, {0.2F + 0.1F, 0.1F + 0.1F}, 0.2F));          // 0.14 away
  // Turned a quarter, the long side runs north: 0.3 north of the centre is inside.
  CHECK(footprint_meets_disk(block_at(0.0F, 0.0F, 90.0F), {0.0F, 0.3F}, 0.11F));
  CHECK_FALSE(footprint_meets_disk(block_at(0.0F, 0.0F, 0.0F), {0.0F, 0.3F}, 0.11F));
}
