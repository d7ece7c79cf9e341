// Loading worlds that are right: the default world, defaults, unit conversion, picture files, error text.

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "sim/world/world_file.hpp"
#include "tests/unit/memory/temporary_directory.hpp"
#include "tests/unit/world/world_test_support.hpp"

using namespace leash::sim;
using Catch::Matchers::Contains;
using leash::test::kSmallRoomHead;
using leash::test::write_file;
using Catch::Matchers::WithinAbs;

namespace {

constexpr float kHalfPi = std::numbers::pi_v<float> / 2.0F;

void check_block(const WorldDescription& world, const std::string& name, RgbColour colour, float x_m, float y_m) {
  INFO("block " << name);
  const Block* block = world.block(name);
  REQUIRE(block != nullptr);
  CHECK(block->colour.red == colour.red);
  CHECK(block->colour.green == colour.green);
  CHECK(block->colour.blue == colour.blue);
  CHECK(block->x_m == x_m);
  CHECK(block->y_m == y_m);
  CHECK(block->size_x_m == 0.3F);
  CHECK(block->size_y_m == 0.3F);
  CHECK(block->height_m == 0.25F);
  CHECK(block->yaw_rad == 0.0F);
}

}  // namespace

TEST_CASE("the default world fig4.yaml is the paper's Fig. 4 room") {
  const WorldLoad load = load_world_file(std::string(LEASH_WORLDS_DIR) + "/fig4.yaml");
  INFO(load.describe());
  REQUIRE(load.ok());
  const WorldDescription& world = load.world();
  CHECK(world.room_width_m == 6.0F);
  CHECK(world.room_depth_m == 6.0F);
  CHECK(world.wall_height_m == 1.5F);
  CHECK(world.start.x_m == 3.0F);
  CHECK(world.start.y_m == 3.0F);
  CHECK_THAT(world.start.heading_rad, WithinAbs(kHalfPi, 1e-6));

  REQUIRE(world.blocks.size() == 3);
  check_block(world, "P", {255, 255, 255}, 3.0F, 5.0F);
  check_block(world, "A", {220, 40, 40}, 1.0F, 2.5F);
  check_block(world, "B", {40, 70, 220}, 4.8F, 1.0F);

  // A teaching route for each of the four legs of pick-and-place.
  REQUIRE(world.routes.size() == 4);
  for (const auto& [from, to] : {std::pair{"P", "A"}, {"A", "P"}, {"P", "B"}, {"B", "P"}}) {
    const TeachingRoute* route = world.route(from, to);
    REQUIRE(route != nullptr);
    CHECK_FALSE(route->via.empty());
  }
  CHECK(world.route("A", "B") == nullptr);
  CHECK(world.route("P", "A")->via[0].x_m == 1.3F);

  // Three or four generated pictures per wall, each with its own seed, leaving bare wall on every wall.
  std::map<Wall, float> covered_m;
  std::map<Wall, int> count;
  std::set<std::uint64_t> seeds;
  for (const WallPicture& picture : world.pictures) {
    CHECK(picture.image_file.empty());
    covered_m[picture.wall] += picture.width_m;
    ++count[picture.wall];
    seeds.insert(picture.seed);
  }
  CHECK(seeds.size() == world.pictures.size());
  for (const Wall wall : {Wall::south, Wall::east, Wall::north, Wall::west}) {
    INFO("wall " << static_cast<int>(wall));
    CHECK(count[wall] >= 3);
    CHECK(count[wall] <= 4);
    CHECK(covered_m[wall] < 0.8F * 6.0F);
  }
}

TEST_CASE("optional keys take their documented defaults, and degrees become radians") {
  const WorldLoad load = parse_world(kSmallRoomHead +
                                         "blocks:\n"
                                         "  - {name: P, colour: [1, 2, 3], x_m: 1, y_m: 1, height_m: 0.25}\n"
                                         "  - {name: Q, colour: [1, 2, 3], x_m: 5, y_m: 4, height_m: 0.25, yaw_deg: -45}\n",
                                     "test.yaml", "");
  INFO(load.describe());
  REQUIRE(load.ok());
  const WorldDescription& world = load.world();
  CHECK(world.wall_gray == 150);
  CHECK(world.floor_gray == 90);
  CHECK(world.ceiling_gray == 200);
  CHECK(world.pictures.empty());
  CHECK(world.blocks[0].size_x_m == 0.3F);
  CHECK(world.blocks[0].size_y_m == 0.3F);
  CHECK(world.blocks[0].yaw_rad == 0.0F);
  CHECK_THAT(world.blocks[1].yaw_rad, WithinAbs(-kHalfPi / 2.0F, 1e-6));
  CHECK_THAT(world.start.heading_rad, WithinAbs(kHalfPi, 1e-6));
  CHECK(world.blocks[0].presence == 1.0F);
  CHECK_FALSE(world.blocks[0].occasional());
  CHECK(load.describe().empty());
}

TEST_CASE("the detour world is the default world with an occasional obstacle on the way from P to B") {
  const WorldLoad load = load_world_file(std::string(LEASH_WORLDS_DIR) + "/detour.yaml");
  INFO(load.describe());
  REQUIRE(load.ok());
  const Block* obstacle = load.world().block("O");
  REQUIRE(obstacle != nullptr);
  CHECK(obstacle->presence == 0.5F);
  CHECK(obstacle->occasional());
  for (const char* name : {"P", "A", "B"}) CHECK_FALSE(load.world().block(name)->occasional());
}

TEST_CASE("blocks may touch each other and the walls") {
  const WorldLoad load = parse_world(kSmallRoomHead +
                                         "blocks:\n"
                                         "  - {name: P, colour: [1, 2, 3], x_m: 0.15, y_m: 0.15, height_m: 0.25}\n"
                                         "  - {name: Q, colour: [1, 2, 3], x_m: 0.45, y_m: 0.15, height_m: 0.25}\n"
                                         "  - {name: R, colour: [1, 2, 3], x_m: 5.85, y_m: 4.85, height_m: 0.25}\n",
                                     "test.yaml", "");
  INFO(load.describe());
  CHECK(load.ok());
}

TEST_CASE("a picture may come from a PGM file, found relative to the world file's folder") {
  const leash::test::TemporaryDirectory folder;
  std::filesystem::create_directory(folder / "posters");
  write_file(folder / "posters" / "two.pgm", std::string("P5 2 1 255\n") + '\x10' + '\xF0');
  write_file(folder / "room.yaml", kSmallRoomHead +
                                       "pictures:\n"
                                       "  - {wall: west, along_m: 1, width_m: 2, bottom_m: 0.2, height_m: 1,"
                                       " image_file: posters/two.pgm}\n");
  const WorldLoad load = load_world_file((folder / "room.yaml").string());
  INFO(load.describe());
  REQUIRE(load.ok());
  REQUIRE(load.world().pictures.size() == 1);
  const WallPicture& picture = load.world().pictures[0];
  CHECK(picture.wall == Wall::west);
  CHECK(picture.image_file == (folder / "posters" / "two.pgm").string());
}

TEST_CASE("an error describes itself as file:line: field: message") {
  const WorldFileError error{"worlds/x.yaml", 14, "blocks[2].colour", "expected [r, g, b] with 0..255 values"};
  CHECK(error.describe() == "worlds/x.yaml:14: blocks[2].colour: expected [r, g, b] with 0..255 values");
  CHECK(WorldFileError{"x.yaml", 0, "", "cannot read the world file"}.describe() == "x.yaml: cannot read the world file");
  CHECK(WorldFileError{"x.yaml", 3, "", "illegal map value"}.describe() == "x.yaml:3: illegal map value");
}

TEST_CASE("a world file that cannot be read is an error without a line") {
  const WorldLoad load = load_world_file("/nonexistent/world.yaml");
  REQUIRE_FALSE(load.ok());
  CHECK(load.error().file == "/nonexistent/world.yaml");
  CHECK(load.error().line == 0);
  CHECK_THAT(load.error().message, Contains("cannot read"));
}
