// The renderer's geometry against the pinhole model worked out by hand: where a picture's edges, a block's top
// and a block's faces land in the image, and what gray each surface shows.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "firmware/io/gray_image.hpp"
#include "sim/physics/bullet_scene.hpp"
#include "sim/render/camera_renderer.hpp"
#include "tests/sil/render/render_worlds.hpp"

using namespace leash;
using sim::Wall;

namespace {

constexpr float kCentreX_px = (GrayImage::kWidth_px - 1) / 2.0F;
constexpr float kCentreY_px = (GrayImage::kHeight_px - 1) / 2.0F;
constexpr float kHalfPi = std::numbers::pi_v<float> / 2.0F;

float focal_px() { return GrayImage::focal_length_px(); }

/// Pinhole model: the row showing height z_m on a surface at depth_m along the optical axis.
float predicted_row(float z_m, float depth_m, float camera_height_m = sim::kCameraMountHeight_m) {
  return kCentreY_px - (z_m - camera_height_m) * focal_px() / depth_m;
}

/// Pinhole model: the column showing a point lateral_m to the right of the optical axis at depth_m.
float predicted_column(float lateral_m, float depth_m) { return kCentreX_px + lateral_m * focal_px() / depth_m; }

GrayImage render(const sim::WorldDescription& world, const sim::CameraPose& pose) {
  const sim::BulletScene scene(world);
  sim::CameraRenderer renderer(scene, test::noiseless());
  GrayImage image;
  renderer.render(pose, image, 1);
  return image;
}

/// Shading of a face of normal (normal_x, normal_y, normal_z) under the default light (azimuth 30 degrees,
/// elevation 45 degrees, ambient 0.7, diffuse 0.3), worked out from the parameters' documentation.
float default_shading(float normal_x, float normal_y, float normal_z) {
  const float horizontal = std::cos(0.7853982F);
  return 0.7F + 0.3F * (normal_x * horizontal * std::cos(0.5235988F) + normal_y * horizontal * std::sin(0.5235988F) +
                        normal_z * std::sin(0.7853982F));
}

float luma(int red, int green, int blue) { return 0.299F * red + 0.587F * green + 0.114F * blue; }

}  // namespace

TEST_CASE("Renderer: a picture's edges appear in the columns and rows the pinhole model predicts, on every wall") {
  // The camera stands 2 m from the middle of a wall and faces it; the poster's left edge hangs 0.5 m right of the
  // optical axis (as seen facing the wall), its right edge 1.1 m, from 0.5 m to 1.1 m above the floor.
  struct Case {
    Wall wall;
    sim::CameraPose pose;
  };
  const Case cases[] = {
      {Wall::north, {3.0F, 4.0F, sim::kCameraMountHeight_m, kHalfPi}},
      {Wall::east, {4.0F, 3.0F, sim::kCameraMountHeight_m, 0.0F}},
      {Wall::south, {3.0F, 2.0F, sim::kCameraMountHeight_m, -kHalfPi}},
      {Wall::west, {2.0F, 3.0F, sim::kCameraMountHeight_m, 2.0F * kHalfPi}},
  };
  const test::PosterFile poster;
  for (const Case& c : cases) {
    CAPTURE(static_cast<int>(c.wall));
    sim::WorldDescription world = test::empty_room();
    world.pictures = {poster.on(c.wall, 3.5F, 0.6F, 0.5F, 0.6F)};
    const GrayImage image = render(world, c.pose);
    const auto in_poster = [&](int x, int y) { return image.at(x, y) == test::kPosterGray; };

    const int middle_row = 30;
    int first_column = -1;
    int last_column = -1;
    for (int x = 0; x < GrayImage::kWidth_px; ++x) {
      if (in_poster(x, middle_row)) {
        if (first_column < 0) first_column = x;
        last_column = x;
      }
    }
    CHECK(std::abs(static_cast<float>(first_column) - predicted_column(0.5F, 2.0F)) <= 1.0F);  // 108.1
    CHECK(std::abs(static_cast<float>(last_column) - predicted_column(1.1F, 2.0F)) <= 1.0F);   // 142.3

    // A straight edge stays straight (pinhole, not cylindrical): the same rows in every column of the poster.
    for (const int x : {first_column + 1, (first_column + last_column) / 2, last_column - 1}) {
      CAPTURE(x);
      int top_row = -1;
      int bottom_row = -1;
      for (int y = 0; y < GrayImage::kHeight_px; ++y) {
        if (in_poster(x, y)) {
          if (top_row < 0) top_row = y;
          bottom_row = y;
        }
      }
      CHECK(std::abs(static_cast<float>(bottom_row) - predicted_row(0.5F, 2.0F)) <= 1.0F);  // 48.1
      CHECK(std::abs(static_cast<float>(top_row) - predicted_row(1.1F, 2.0F)) <= 1.0F);     // 13.8
    }
    // Beside the poster: bare wall, up to the image's top row (the wall's top, 1.5 m, would be at row -9), and the
    // floor below the wall's foot (row 70).
    CHECK(image.at(40, middle_row) == world.wall_gray);
    CHECK(image.at(40, 0) == world.wall_gray);
    CHECK(image.at(40, GrayImage::kHeight_px - 1) == world.floor_gray);
  }
}

TEST_CASE("Renderer: a block in front hides the wall below its top, and the wall shows above it") {
  // Camera at the room's centre facing north; a red block 0.4 m high (above the camera) whose front face stands
  // 0.8 m ahead; behind it, on the north wall 3 m ahead, a poster from 0.2 m to 1.0 m.
  const test::PosterFile poster;
  sim::WorldDescription world = test::empty_room();
  world.pictures = {poster.on(Wall::north, 2.5F, 1.0F, 0.2F, 0.8F)};
  world.blocks = {{"A", {200, 30, 30}, 3.0F, 4.0F, 0.4F, 0.4F, 0.4F, 0.0F}};
  const GrayImage image = render(world, {3.0F, 3.0F, sim::kCameraMountHeight_m, kHalfPi});

  // The south face (normal -y), seen head-on.
  const auto face_gray = static_cast<std::uint8_t>(std::lround(luma(200, 30, 30) * default_shading(0, -1, 0)));
  const int x = 80;
  int first_block_row = -1;
  for (int y = 0; y < GrayImage::kHeight_px && first_block_row < 0; ++y) {
    if (image.at(x, y) == face_gray) first_block_row = y;
  }
  REQUIRE(first_block_row >= 0);
  CHECK(std::abs(static_cast<float>(first_block_row) - predicted_row(0.4F, 0.8F)) <= 1.0F);  // 45.2
  // From the block's top down to where the floor in front of it starts, only the block.
  const int floor_row = static_cast<int>(std::ceil(predicted_row(0.0F, 0.8F)));  // 102.3
  for (int y = first_block_row; y < floor_row; ++y) CHECK(image.at(x, y) == face_gray);
  CHECK(image.at(x, floor_row + 1) == world.floor_gray);
  // Just above the block's top: the poster (its lower part, behind the block, is hidden).
  CHECK(image.at(x, first_block_row - 1) == test::kPosterGray);
  CHECK(image.at(x, static_cast<int>(predicted_row(0.9F, 3.0F))) == test::kPosterGray);  // row 36.6
  // Above the poster's top, the bare wall; above the wall's top (row 13.8), the ceiling.
  CHECK(image.at(x, static_cast<int>(predicted_row(1.2F, 3.0F))) == world.wall_gray);
  CHECK(image.at(x, 0) == world.ceiling_gray);
}

TEST_CASE("Renderer: the two faces of a block seen across its corner differ in gray") {
  // A white block turned 45 degrees points a corner at the camera: its south-west face (normal at 225 degrees)
  // shows left of the centre, its south-east face (315 degrees) right of it.
  sim::WorldDescription world = test::empty_room();
  world.blocks = {{"P", {255, 255, 255}, 3.0F, 4.0F, 0.4F, 0.4F, 0.4F, 0.7853982F}};
  const GrayImage image = render(world, {3.0F, 3.0F, sim::kCameraMountHeight_m, kHalfPi});

  const float diagonal = std::sqrt(0.5F);
  const auto south_west = static_cast<std::uint8_t>(std::lround(255.0F * default_shading(-diagonal, -diagonal, 0)));
  const auto south_east = static_cast<std::uint8_t>(std::lround(255.0F * default_shading(diagonal, -diagonal, 0)));
  REQUIRE(std::abs(south_west - south_east) > 30);  // 126 and 193
  // Row 80 meets the faces 0.12 to 0.17 m above the floor. The corner, 0.28 m in front of the centre, stands on
  // the optical axis (column 79.5); the side corners 0.28 m left and right of it, 1 m ahead (columns 47 and 112).
  // Every column between shows one face's gray or the other's, with the edge crisp between columns 79 and 80.
  const int row = 80;
  for (int x = 50; x <= 109; ++x) {
    CAPTURE(x);
    CHECK(image.at(x, row) == (x <= 79 ? south_west : south_east));
  }
}

TEST_CASE("Renderer: a block lower than the camera shows its top face between its front edge and its back edge") {
  // A blue block 0.2 m high, 0.4 m deep, its front face 0.8 m ahead and its back 1.2 m: the camera (0.3 m)
  // looks down onto its top.
  sim::WorldDescription world = test::empty_room();
  world.blocks = {{"B", {40, 70, 220}, 3.0F, 4.0F, 0.4F, 0.4F, 0.2F, 0.0F}};
  const GrayImage image = render(world, {3.0F, 3.0F, sim::kCameraMountHeight_m, kHalfPi});

  const float colour_luma = luma(40, 70, 220);
  const auto front_gray = static_cast<std::uint8_t>(std::lround(colour_luma * default_shading(0, -1, 0)));
  const auto top_gray = static_cast<std::uint8_t>(std::lround(colour_luma * default_shading(0, 0, 1)));
  const int x = 80;
  int first_top_row = -1;
  int first_front_row = -1;
  for (int y = 0; y < GrayImage::kHeight_px; ++y) {
    if (first_top_row < 0 && image.at(x, y) == top_gray) first_top_row = y;
    if (first_front_row < 0 && image.at(x, y) == front_gray) first_front_row = y;
  }
  REQUIRE(first_top_row >= 0);
  REQUIRE(first_front_row >= 0);
  CHECK(std::abs(static_cast<float>(first_top_row) - predicted_row(0.2F, 1.2F)) <= 1.0F);    // 69.0
  CHECK(std::abs(static_cast<float>(first_front_row) - predicted_row(0.2F, 0.8F)) <= 1.0F);  // 73.8
  for (int y = first_top_row; y < first_front_row; ++y) CHECK(image.at(x, y) == top_gray);
  // Over the block, the foot of the north wall.
  CHECK(image.at(x, first_top_row - 2) == world.wall_gray);
}

TEST_CASE("Renderer: a block taken out of the room is not seen, and the room looks as if it had none") {
  sim::WorldDescription world = test::empty_room();
  world.blocks = {{"O", {200, 30, 30}, 3.0F, 4.0F, 0.4F, 0.4F, 0.4F, 0.0F}};
  const sim::CameraPose pose{3.0F, 3.0F, sim::kCameraMountHeight_m, kHalfPi};
  sim::BulletScene scene(world);
  sim::CameraRenderer renderer(scene, test::noiseless());
  GrayImage with_block;
  renderer.render(pose, with_block, 1);
  scene.set_block_present(0, false);
  GrayImage without_block;
  renderer.render(pose, without_block, 1);
  sim::WorldDescription empty = world;
  empty.blocks.clear();
  const GrayImage empty_room = render(empty, pose);
  CHECK(without_block.pixels == empty_room.pixels);
  CHECK(with_block.pixels != empty_room.pixels);
}
