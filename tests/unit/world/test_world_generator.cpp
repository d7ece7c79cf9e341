// The generated world family (sim/world/world_generator.hpp) and the world writer (sim/world/world_writer.hpp):
// every world of seeds 1-300 is one the loader accepts and reads back unchanged, and meets the layout rules of
// WorldGeneratorParameters; a seed always gives the same bytes.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/world/block_footprint.hpp"
#include "host/memory_file/read_file.hpp"
#include "sim/world/world_file.hpp"
#include "sim/world/world_generator.hpp"
#include "sim/world/world_writer.hpp"
#include "tests/unit/memory/temporary_directory.hpp"

using namespace leash::sim;
using Catch::Matchers::Contains;

namespace {

constexpr std::uint64_t kLastSeed = 300;
/// Coordinates are drawn on a 1 mm grid; geometry checked on them may be off by that much.
constexpr double kGridM = 1e-3;

/// The worlds of seeds 1..kLastSeed, drawn once for all the cases below.
const std::vector<WorldDescription>& generated_worlds() {
  static const std::vector<WorldDescription> worlds = [] {
    std::vector<WorldDescription> drawn;
    for (std::uint64_t seed = 1; seed <= kLastSeed; ++seed) {
      const WorldGeneration generation = generate_world(seed);
      INFO("seed " << seed << ": " << generation.error());
      REQUIRE(generation.ok());
      drawn.push_back(generation.world());
    }
    return drawn;
  }();
  return worlds;
}

double distance_m(FloorPoint a, FloorPoint b) { return std::hypot(double{a.x_m} - b.x_m, double{a.y_m} - b.y_m); }
FloorPoint centre_of(const Block& block) { return {block.x_m, block.y_m}; }

/// The block called `name`; a missing one fails the test case (a throw, which the compiler knows does not return).
const Block& block_named(const WorldDescription& world, const std::string& name) {
  const Block* block = world.block(name);
  if (block == nullptr) throw std::runtime_error("the world has no block " + name);
  return *block;
}

/// Positive on the left of the line from `from` toward `to`, negative on its right.
double signed_offset_m(FloorPoint point, FloorPoint from, FloorPoint to) {
  const double dx = double{to.x_m} - from.x_m;
  const double dy = double{to.y_m} - from.y_m;
  return (dx * (double{point.y_m} - from.y_m) - dy * (double{point.x_m} - from.x_m)) / std::hypot(dx, dy);
}

double distance_to_segment_m(FloorPoint point, FloorPoint a, FloorPoint b) {
  const double dx = double{b.x_m} - a.x_m;
  const double dy = double{b.y_m} - a.y_m;
  const double t =
      std::clamp(((double{point.x_m} - a.x_m) * dx + (double{point.y_m} - a.y_m) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(double{point.x_m} - (a.x_m + t * dx), double{point.y_m} - (a.y_m + t * dy));
}

bool inside(FloorPoint point, const WorldDescription& world, double clearance_m) {
  return point.x_m >= clearance_m && point.x_m <= world.room_width_m - clearance_m && point.y_m >= clearance_m &&
         point.y_m <= world.room_depth_m - clearance_m;
}

float wall_length_m(Wall wall, const WorldDescription& world) {
  return wall == Wall::south || wall == Wall::north ? world.room_width_m : world.room_depth_m;
}

void check_same_world(const WorldDescription& loaded, const WorldDescription& drawn) {
  CHECK(loaded.room_width_m == drawn.room_width_m);
  CHECK(loaded.room_depth_m == drawn.room_depth_m);
  CHECK(loaded.wall_height_m == drawn.wall_height_m);
  CHECK(loaded.wall_gray == drawn.wall_gray);
  CHECK(loaded.floor_gray == drawn.floor_gray);
  CHECK(loaded.ceiling_gray == drawn.ceiling_gray);
  CHECK(loaded.start.x_m == drawn.start.x_m);
  CHECK(loaded.start.y_m == drawn.start.y_m);
  CHECK(loaded.start.heading_rad == drawn.start.heading_rad);
  REQUIRE(loaded.pictures.size() == drawn.pictures.size());
  for (std::size_t i = 0; i < drawn.pictures.size(); ++i) {
    INFO("pictures[" << i << "]");
    CHECK(loaded.pictures[i].wall == drawn.pictures[i].wall);
    CHECK(loaded.pictures[i].along_m == drawn.pictures[i].along_m);
    CHECK(loaded.pictures[i].width_m == drawn.pictures[i].width_m);
    CHECK(loaded.pictures[i].bottom_m == drawn.pictures[i].bottom_m);
    CHECK(loaded.pictures[i].height_m == drawn.pictures[i].height_m);
    CHECK(loaded.pictures[i].seed == drawn.pictures[i].seed);
    CHECK(loaded.pictures[i].image_file == drawn.pictures[i].image_file);
  }
  REQUIRE(loaded.blocks.size() == drawn.blocks.size());
  for (std::size_t i = 0; i < drawn.blocks.size(); ++i) {
    INFO("blocks[" << i << "]");
    const Block& a = loaded.blocks[i];
    const Block& b = drawn.blocks[i];
    CHECK(a.name == b.name);
    CHECK((a.colour.red == b.colour.red && a.colour.green == b.colour.green && a.colour.blue == b.colour.blue));
    CHECK(a.x_m == b.x_m);
    CHECK(a.y_m == b.y_m);
    CHECK(a.size_x_m == b.size_x_m);
    CHECK(a.size_y_m == b.size_y_m);
    CHECK(a.height_m == b.height_m);
    CHECK(a.yaw_rad == b.yaw_rad);
    CHECK(a.presence == b.presence);
  }
  REQUIRE(loaded.routes.size() == drawn.routes.size());
  for (std::size_t i = 0; i < drawn.routes.size(); ++i) {
    INFO("routes[" << i << "]");
    CHECK(loaded.routes[i].from == drawn.routes[i].from);
    CHECK(loaded.routes[i].to == drawn.routes[i].to);
    REQUIRE(loaded.routes[i].via.size() == drawn.routes[i].via.size());
    for (std::size_t v = 0; v < drawn.routes[i].via.size(); ++v) {
      CHECK(loaded.routes[i].via[v].x_m == drawn.routes[i].via[v].x_m);
      CHECK(loaded.routes[i].via[v].y_m == drawn.routes[i].via[v].y_m);
    }
  }
}

/// Every straight stretch of `path` passes `clearance_m` clear of each block (its circumscribed circle) that does
/// not stand at one of the stretch's ends.
void check_path_clear(const std::vector<FloorPoint>& path, const WorldDescription& world, double clearance_m) {
  for (std::size_t leg = 0; leg + 1 < path.size(); ++leg) {
    for (const Block& block : world.blocks) {
      const double at_start_m = distance_m(centre_of(block), path[leg]);
      const double at_end_m = distance_m(centre_of(block), path[leg + 1]);
      if (at_start_m == 0.0 || at_end_m == 0.0) continue;
      const double circumradius_m = 0.5 * std::hypot(double{block.size_x_m}, double{block.size_y_m});
      INFO("stretch " << leg << ", block " << block.name);
      CHECK(distance_to_segment_m(centre_of(block), path[leg], path[leg + 1]) - circumradius_m >=
            clearance_m - kGridM);
    }
  }
}

}  // namespace

TEST_CASE("every generated world of seeds 1-300 is written and loaded back as the same description") {
  const leash::test::TemporaryDirectory folder;
  for (std::uint64_t seed = 1; seed <= kLastSeed; ++seed) {
    INFO("seed " << seed);
    const WorldDescription& drawn = generated_worlds()[seed - 1];
    const std::string path = (folder / ("world-" + std::to_string(seed) + ".yaml")).string();
    REQUIRE_FALSE(write_world_file(path, drawn, generated_world_comment(seed)));
    const WorldLoad load = load_world_file(path);
    INFO(load.describe());
    REQUIRE(load.ok());
    check_same_world(load.world(), drawn);
  }
}

TEST_CASE("generated rooms and pictures stay within the generator's ranges") {
  const WorldGeneratorParameters p;
  CHECK(p.room_side_min_m == 4.0F);
  CHECK(p.room_side_max_m == 9.0F);
  CHECK(p.pictures_min == 10);
  CHECK(p.pictures_max == 20);
  std::set<float> widths_m;
  for (std::uint64_t seed = 1; seed <= kLastSeed; ++seed) {
    INFO("seed " << seed);
    const WorldDescription& world = generated_worlds()[seed - 1];
    CHECK(world.room_width_m >= p.room_side_min_m);
    CHECK(world.room_width_m <= p.room_side_max_m);
    CHECK(world.room_depth_m >= p.room_side_min_m);
    CHECK(world.room_depth_m <= p.room_side_max_m);
    widths_m.insert(world.room_width_m);
    CHECK(world.pictures.size() >= static_cast<std::size_t>(p.pictures_min));
    CHECK(world.pictures.size() <= static_cast<std::size_t>(p.pictures_max));

    std::set<std::uint64_t> seeds;
    std::map<Wall, std::vector<const WallPicture*>> on_wall;
    for (const WallPicture& picture : world.pictures) {
      CHECK(picture.image_file.empty());
      seeds.insert(picture.seed);
      CHECK(picture.width_m >= p.picture_width_min_m);
      CHECK(picture.width_m <= p.picture_width_max_m);
      CHECK(picture.height_m >= p.picture_height_min_m);
      CHECK(picture.height_m <= p.picture_height_max_m);
      CHECK(picture.bottom_m >= p.picture_bottom_min_m);
      CHECK(picture.bottom_m <= p.picture_bottom_max_m);
      on_wall[picture.wall].push_back(&picture);
    }
    CHECK(seeds.size() == world.pictures.size());  // each picture its own art
    // Side by side with bare wall between them and at both corners (the loader only forbids overlaps).
    for (auto& [wall, pictures] : on_wall) {
      std::sort(pictures.begin(), pictures.end(),
                [](const WallPicture* a, const WallPicture* b) { return a->along_m < b->along_m; });
      float free_from_m = 0.0F;
      for (const WallPicture* picture : pictures) {
        CHECK(picture->along_m - free_from_m >= p.picture_gap_min_m - kGridM);
        free_from_m = picture->along_m + picture->width_m;
      }
      CHECK(wall_length_m(wall, world) - free_from_m >= p.picture_gap_min_m - kGridM);
    }
  }
  CHECK(widths_m.size() > kLastSeed / 2);  // drawn across the range, not a few sizes
}

TEST_CASE("generated blocks stand well apart and the robot starts clear of them, facing P") {
  const WorldGeneratorParameters p;
  for (std::uint64_t seed = 1; seed <= kLastSeed; ++seed) {
    INFO("seed " << seed);
    const WorldDescription& world = generated_worlds()[seed - 1];
    REQUIRE(world.blocks.size() == 3);
    const Block* pick = world.block("P");
    const Block* small_drop = world.block("A");
    const Block* big_drop = world.block("B");
    REQUIRE(pick != nullptr);
    REQUIRE(small_drop != nullptr);
    REQUIRE(big_drop != nullptr);
    CHECK((pick->colour.red == 255 && pick->colour.green == 255 && pick->colour.blue == 255));
    CHECK((small_drop->colour.red == 220 && small_drop->colour.green == 40 && small_drop->colour.blue == 40));
    CHECK((big_drop->colour.red == 40 && big_drop->colour.green == 70 && big_drop->colour.blue == 220));
    const double separation_m = 0.4 * std::min(world.room_width_m, world.room_depth_m);
    for (const Block& block : world.blocks) {
      INFO("block " << block.name);
      CHECK(block.size_x_m == 0.3F);
      CHECK(block.size_y_m == 0.3F);
      CHECK(block.height_m == 0.25F);
      CHECK(inside(centre_of(block), world, p.block_wall_clearance_m - kGridM));
      for (const Block& other : world.blocks) {
        if (&other != &block) CHECK(distance_m(centre_of(block), centre_of(other)) >= separation_m);
      }
      CHECK_FALSE(footprint_meets_disk(block, {world.start.x_m, world.start.y_m}, 1.0F));
    }
    const FloorPoint start{world.start.x_m, world.start.y_m};
    CHECK(inside(start, world, p.start_wall_clearance_m));
    CHECK(distance_m(start, centre_of(*pick)) == Approx(p.start_distance_m).margin(kGridM));
    const double to_pick_rad = std::atan2(double{pick->y_m} - start.y_m, double{pick->x_m} - start.x_m);
    CHECK(std::abs(std::remainder(world.start.heading_rad - to_pick_rad, 2.0 * std::numbers::pi)) < 0.002);
    check_path_clear({start, centre_of(*pick)}, world, p.leg_block_clearance_m);
  }
}

TEST_CASE("generated routes keep each way out apart from its way back and meet in front of P, as in fig4.yaml") {
  const WorldGeneratorParameters p;
  for (std::uint64_t seed = 1; seed <= kLastSeed; ++seed) {
    INFO("seed " << seed);
    const WorldDescription& world = generated_worlds()[seed - 1];
    REQUIRE(world.routes.size() == 4);
    const FloorPoint pick = centre_of(block_named(world, "P"));
    const TeachingRoute* back_from_a = world.route("A", "P");
    const TeachingRoute* back_from_b = world.route("B", "P");
    REQUIRE(back_from_a != nullptr);
    REQUIRE(back_from_b != nullptr);
    REQUIRE(back_from_a->via.size() == 2);
    REQUIRE(back_from_b->via.size() == 2);
    // One approach point for both ways back, on the room-centre side of P.
    const FloorPoint approach = back_from_a->via[1];
    CHECK(approach.x_m == back_from_b->via[1].x_m);
    CHECK(approach.y_m == back_from_b->via[1].y_m);
    CHECK(distance_m(approach, pick) == Approx(p.approach_distance_m).margin(kGridM));
    const FloorPoint room_centre{world.room_width_m / 2.0F, world.room_depth_m / 2.0F};
    // On the ray from P toward the centre: on it within the grid, and ahead of P, not behind.
    CHECK(std::abs(signed_offset_m(approach, pick, room_centre)) < 2.0 * kGridM);
    CHECK((double{approach.x_m} - pick.x_m) * (double{room_centre.x_m} - pick.x_m) +
              (double{approach.y_m} - pick.y_m) * (double{room_centre.y_m} - pick.y_m) > 0.0);
    // At P, A on one side of the way back in and B on the other.
    CHECK(signed_offset_m(centre_of(block_named(world, "A")), pick, approach) *
              signed_offset_m(centre_of(block_named(world, "B")), pick, approach) < 0.0);

    for (const char* drop_name : {"A", "B"}) {
      INFO("drop block " << drop_name);
      const FloorPoint drop = centre_of(block_named(world, drop_name));
      const TeachingRoute* out = world.route("P", drop_name);
      const TeachingRoute* back = world.route(drop_name, "P");
      REQUIRE(out != nullptr);
      REQUIRE(out->via.size() == 1);
      for (const TeachingRoute* route : {out, back}) {
        for (const FloorPoint& via : route->via) {
          CHECK(inside(via, world, p.via_wall_clearance_m));
          for (const Block& block : world.blocks) {
            CHECK_FALSE(footprint_meets_disk(block, via, p.via_block_clearance_m));
          }
          // Every way to and from this block stays on its side of the way back in to P (which ends on it).
          if (distance_m(via, approach) > 0.0) {
            CHECK(signed_offset_m(via, pick, approach) * signed_offset_m(drop, pick, approach) > 0.0);
          }
        }
      }
      // The way out and the way back on opposite sides of the straight line P-X; the approach point on the way
      // back's side.
      const double out_side = signed_offset_m(out->via[0], pick, drop);
      const double back_side = signed_offset_m(back->via[0], pick, drop);
      CHECK(out_side * back_side < 0.0);
      CHECK(std::abs(out_side) >= p.via_offset_min_m - kGridM);
      CHECK(std::abs(back_side) >= p.via_offset_min_m - kGridM);
      CHECK(signed_offset_m(approach, pick, drop) * back_side > 0.0);
      check_path_clear({pick, out->via[0], drop}, world, p.leg_block_clearance_m);
      check_path_clear({drop, back->via[0], approach, pick}, world, p.leg_block_clearance_m);
    }
  }
}

TEST_CASE("a world with an occasional obstacle is written with its presence and loaded back the same") {
  WorldDescription world = generated_worlds()[0];
  Block obstacle = block_named(world, "P");
  obstacle.name = "O";
  obstacle.presence = 0.25F;
  obstacle.x_m = 0.5F * world.room_width_m;
  obstacle.y_m = 0.5F * world.room_depth_m + 1.0F;
  world.blocks.push_back(obstacle);
  const leash::test::TemporaryDirectory folder;
  const std::string path = (folder / "occasional.yaml").string();
  REQUIRE_FALSE(write_world_file(path, world, "# an occasional obstacle\n"));
  CHECK_THAT(leash::as_text(leash::read_file(path, 1U << 20U)), Contains("presence: 0.25}"));
  const WorldLoad load = load_world_file(path);
  INFO(load.describe());
  REQUIRE(load.ok());
  check_same_world(load.world(), world);
}

TEST_CASE("a seed always writes the same bytes, and different seeds different worlds") {
  const WorldGeneration first = generate_world(42);
  const WorldGeneration again = generate_world(42);
  REQUIRE(first.ok());
  REQUIRE(again.ok());
  const std::string text = world_file_text(first.world(), generated_world_comment(42));
  CHECK(world_file_text(again.world(), generated_world_comment(42)) == text);
  CHECK_THAT(text, Contains("# Generated by leash_world_gen --seed 42 "));

  const leash::test::TemporaryDirectory folder;
  const std::string path = (folder / "world-42.yaml").string();
  REQUIRE_FALSE(write_world_file(path, first.world(), generated_world_comment(42)));
  CHECK(leash::as_text(leash::read_file(path, 1U << 20U)) == text);

  std::set<std::string> texts;
  for (const WorldDescription& world : generated_worlds()) texts.insert(world_file_text(world));
  CHECK(texts.size() == kLastSeed);

  // Pinned: the world of a seed is part of what a measurement on generated worlds means. A change to the
  // generator that moves these changes every world, and results measured on the old ones no longer compare.
  const WorldDescription& seed_one = generated_worlds()[0];
  CHECK(seed_one.room_width_m == 6.833F);
  CHECK(seed_one.room_depth_m == 7.729F);
  CHECK(seed_one.pictures.size() == 20);
  CHECK(block_named(seed_one, "P").x_m == 2.39F);
  CHECK(block_named(seed_one, "P").y_m == 1.848F);
}

TEST_CASE("the writer quotes text that YAML would not read back as written") {
  WorldDescription world;
  world.start = {1.0F, 1.0F, 0.0F};
  Block odd;
  odd.name = "null";
  odd.x_m = 4.0F;
  odd.y_m = 4.0F;
  world.blocks.push_back(odd);
  odd.name = "P: \"big\" #1";
  odd.x_m = 2.0F;
  world.blocks.push_back(odd);
  const WorldLoad load = parse_world(world_file_text(world), "odd.yaml", "");
  INFO(load.describe());
  REQUIRE(load.ok());
  REQUIRE(load.world().blocks.size() == 2);
  CHECK(load.world().blocks[0].name == "null");
  CHECK(load.world().blocks[1].name == "P: \"big\" #1");
  CHECK(load.world().routes.empty());
  CHECK(load.world().pictures.empty());
}

TEST_CASE("parameters that cannot be met give a reason, not a world") {
  WorldGeneratorParameters inverted;
  inverted.picture_width_min_m = 1.5F;
  const WorldGeneration bad_range = generate_world(1, inverted);
  REQUIRE_FALSE(bad_range.ok());
  CHECK_THAT(bad_range.error(), Contains("picture_width_min_m"));

  WorldGeneratorParameters crowded;
  crowded.room_side_max_m = 4.0F;
  crowded.pictures_min = 30;
  crowded.pictures_max = 30;
  const WorldGeneration too_many = generate_world(1, crowded);
  REQUIRE_FALSE(too_many.ok());
  CHECK_THAT(too_many.error(), Contains("hold at most 20 pictures"));

  WorldGeneratorParameters apart;
  apart.block_separation_share = 2.0F;  // farther apart than the room is wide
  apart.layout_attempts = 50;
  const WorldGeneration no_layout = generate_world(1, apart);
  REQUIRE_FALSE(no_layout.ok());
  CHECK_THAT(no_layout.error(), Contains("seed 1: no layout") && Contains("in 50 attempts"));
}
