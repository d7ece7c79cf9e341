#include "sim/world/world_generator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <vector>

#include "host/config/yaml_fields.hpp"
#include "sim/world/block_footprint.hpp"
#include "sim/world/splitmix64.hpp"

namespace leash::sim {
namespace {

using config::number_text;

// ---- drawing on grids ---------------------------------------------------------------------------------------
// Every number is an integer count of grid steps drawn with SplitMix64::in_range, so a seed draws the same on
// every platform; the floats derived from them are then the nearest to a short decimal, which the world file
// prints as written and reads back exactly.

constexpr double kStepsPerUnit = 1000.0;  ///< 1 mm for lengths, 1/1000 for shares

int steps(float value) { return static_cast<int>(std::lround(static_cast<double>(value) * kStepsPerUnit)); }
float from_steps(long count) { return static_cast<float>(static_cast<double>(count) / kStepsPerUnit); }
float on_grid(double value) { return from_steps(std::lround(value * kStepsPerUnit)); }
FloorPoint on_grid(double x_m, double y_m) { return {on_grid(x_m), on_grid(y_m)}; }

/// A value in [low, high] on the 1/1000 grid: metres to the millimetre, or a share.
float draw(SplitMix64& random, float low, float high) { return from_steps(random.in_range(steps(low), steps(high))); }

// ---- plane geometry -----------------------------------------------------------------------------------------

// sqrt rather than hypot: IEEE 754 rounds sqrt exactly, while hypot's last bit may differ between maths libraries.
double length_m(double dx, double dy) { return std::sqrt(dx * dx + dy * dy); }

double distance_m(FloorPoint a, FloorPoint b) { return length_m(double{b.x_m} - a.x_m, double{b.y_m} - a.y_m); }

/// Distance of `point` from the line through `from` toward `to`: positive on its left, negative on its right.
double signed_offset_m(FloorPoint point, FloorPoint from, FloorPoint to) {
  const double along_x = double{to.x_m} - from.x_m;
  const double along_y = double{to.y_m} - from.y_m;
  const double cross = along_x * (double{point.y_m} - from.y_m) - along_y * (double{point.x_m} - from.x_m);
  return cross / length_m(along_x, along_y);
}

double distance_to_segment_m(FloorPoint point, FloorPoint a, FloorPoint b) {
  const double dx = double{b.x_m} - a.x_m;
  const double dy = double{b.y_m} - a.y_m;
  const double length_squared = dx * dx + dy * dy;
  const double along = (double{point.x_m} - a.x_m) * dx + (double{point.y_m} - a.y_m) * dy;
  const double t = length_squared > 0.0 ? std::clamp(along / length_squared, 0.0, 1.0) : 0.0;
  return length_m(double{point.x_m} - (a.x_m + t * dx), double{point.y_m} - (a.y_m + t * dy));
}

bool same_point(FloorPoint a, FloorPoint b) { return a.x_m == b.x_m && a.y_m == b.y_m; }

FloorPoint centre_of(const Block& block) { return {block.x_m, block.y_m}; }

// ---- parameters ---------------------------------------------------------------------------------------------

/// The first parameter that makes drawing impossible or meaningless, or an empty string.
std::string parameter_problem(const WorldGeneratorParameters& p) {
  const auto inverted = [](const char* low, const char* high) { return std::string(low) + " > " + high; };
  if (p.room_side_min_m > p.room_side_max_m) return inverted("room_side_min_m", "room_side_max_m");
  if (p.pictures_min < 0 || p.pictures_min > p.pictures_max) return "pictures_min must be in 0..pictures_max";
  if (!(p.picture_width_min_m > 0.0F) || p.picture_width_min_m > p.picture_width_max_m) {
    return "picture_width_min_m must be > 0 and <= picture_width_max_m";
  }
  if (!(p.picture_height_min_m > 0.0F) || p.picture_height_min_m > p.picture_height_max_m) {
    return "picture_height_min_m must be > 0 and <= picture_height_max_m";
  }
  if (p.picture_bottom_min_m < 0.0F || p.picture_bottom_min_m > p.picture_bottom_max_m) {
    return "picture_bottom_min_m must be >= 0 and <= picture_bottom_max_m";
  }
  if (p.picture_bottom_max_m + p.picture_height_max_m > p.wall_height_m) {
    return "picture_bottom_max_m + picture_height_max_m > wall_height_m: a picture could stand above the wall";
  }
  if (p.picture_gap_min_m < 0.0F) return "picture_gap_min_m must be >= 0";
  if (p.room_side_min_m <= 2.0F * p.block_wall_clearance_m) {
    return "room_side_min_m must exceed twice block_wall_clearance_m, or no block fits";
  }
  if (p.out_via_share_min > p.out_via_share_max) return inverted("out_via_share_min", "out_via_share_max");
  if (p.back_via_share_min > p.back_via_share_max) return inverted("back_via_share_min", "back_via_share_max");
  if (p.via_offset_min_m > p.via_offset_max_m) return inverted("via_offset_min_m", "via_offset_max_m");
  if (p.layout_attempts < 1) return "layout_attempts must be >= 1";
  return {};
}

// ---- pictures -----------------------------------------------------------------------------------------------

constexpr std::array<Wall, 4> kWalls = {Wall::south, Wall::east, Wall::north, Wall::west};

int wall_length_mm(Wall wall, const WorldDescription& world) {
  return steps(wall == Wall::south || wall == Wall::north ? world.room_width_m : world.room_depth_m);
}

/// How many pictures of the smallest width a wall holds, with a gap before each and after the last.
int wall_capacity(int length_mm, const WorldGeneratorParameters& p) {
  return (length_mm - steps(p.picture_gap_min_m)) / (steps(p.picture_width_min_m) + steps(p.picture_gap_min_m));
}

/// `count` pictures side by side along a wall of `length_mm`: widths drawn in turn, each leaving room for the
/// rest at the smallest width, then the wall left over shared out at random among the gaps. Integer millimetres
/// throughout, so no two pictures overlap by a rounding.
void lay_out_wall(SplitMix64& random, Wall wall, int count, int length_mm, const WorldGeneratorParameters& p,
                  std::vector<WallPicture>& pictures) {
  const int gap_mm = steps(p.picture_gap_min_m);
  const int width_min_mm = steps(p.picture_width_min_m);
  const int widths_budget_mm = length_mm - (count + 1) * gap_mm;
  std::vector<int> widths_mm;
  int used_mm = 0;
  for (int index = 0; index < count; ++index) {
    const int still_to_place = count - 1 - index;
    const int widest_mm =
        std::min(steps(p.picture_width_max_m), widths_budget_mm - used_mm - still_to_place * width_min_mm);
    widths_mm.push_back(random.in_range(width_min_mm, widest_mm));
    used_mm += widths_mm.back();
  }
  const std::int64_t spare_mm = widths_budget_mm - used_mm;
  std::vector<std::int64_t> gap_weights;
  std::int64_t weight_sum = 0;
  for (int gap = 0; gap <= count; ++gap) {
    gap_weights.push_back(random.in_range(0, 1000));
    weight_sum += gap_weights.back();
  }
  std::int64_t along_mm = 0;
  for (int index = 0; index < count; ++index) {
    const std::size_t slot = static_cast<std::size_t>(index);
    along_mm += gap_mm + (weight_sum > 0 ? spare_mm * gap_weights[slot] / weight_sum : 0);
    WallPicture picture;
    picture.wall = wall;
    picture.along_m = from_steps(static_cast<long>(along_mm));
    picture.width_m = from_steps(widths_mm[slot]);
    picture.height_m = draw(random, p.picture_height_min_m, p.picture_height_max_m);
    picture.bottom_m = draw(random, p.picture_bottom_min_m, p.picture_bottom_max_m);
    picture.seed = random.next();
    pictures.push_back(picture);
    along_mm += widths_mm[slot];
  }
}

/// The pictures of the room's four walls, or nullopt when the walls cannot hold the number drawn.
std::optional<std::vector<WallPicture>> draw_pictures(SplitMix64& random, const WorldDescription& room,
                                                      const WorldGeneratorParameters& p, std::string& problem) {
  const int count = random.in_range(p.pictures_min, p.pictures_max);
  std::array<int, 4> capacity{};
  int total_capacity = 0;
  for (std::size_t w = 0; w < kWalls.size(); ++w) {
    capacity[w] = wall_capacity(wall_length_mm(kWalls[w], room), p);
    total_capacity += capacity[w];
  }
  if (count > total_capacity) {
    problem = "the walls of a " + number_text(room.room_width_m) + " m x " + number_text(room.room_depth_m) +
              " m room hold at most " + std::to_string(total_capacity) + " pictures of " +
              number_text(p.picture_width_min_m) + " m with " + number_text(p.picture_gap_min_m) + " m gaps, not " +
              std::to_string(count);
    return std::nullopt;
  }
  // Each picture in turn goes to a wall that still has room, a longer wall being likelier.
  std::array<int, 4> on_wall{};
  for (int picture = 0; picture < count; ++picture) {
    int open_length_mm = 0;
    for (std::size_t w = 0; w < kWalls.size(); ++w) {
      if (on_wall[w] < capacity[w]) open_length_mm += wall_length_mm(kWalls[w], room);
    }
    int pick_mm = random.in_range(0, open_length_mm - 1);
    for (std::size_t w = 0; w < kWalls.size(); ++w) {
      if (on_wall[w] >= capacity[w]) continue;
      pick_mm -= wall_length_mm(kWalls[w], room);
      if (pick_mm < 0) {
        ++on_wall[w];
        break;
      }
    }
  }
  std::vector<WallPicture> pictures;
  for (std::size_t w = 0; w < kWalls.size(); ++w) {
    lay_out_wall(random, kWalls[w], on_wall[w], wall_length_mm(kWalls[w], room), p, pictures);
  }
  return pictures;
}

// ---- blocks, start and routes -------------------------------------------------------------------------------

Block make_block(const char* name, RgbColour colour, FloorPoint centre) {
  Block block;
  block.name = name;
  block.colour = colour;
  block.x_m = centre.x_m;
  block.y_m = centre.y_m;
  block.size_x_m = 0.3F;
  block.size_y_m = 0.3F;
  block.height_m = 0.25F;  // lower than the camera (0.3 m): the walls stay visible above the blocks
  return block;
}

struct Layout {
  std::vector<Block> blocks;  ///< P, A, B
  RobotStart start;
  std::vector<TeachingRoute> routes;
};

/// Checks one candidate layout against the rules of WorldGeneratorParameters.
class LayoutRules {
 public:
  LayoutRules(const WorldDescription& room, const std::vector<Block>& blocks, const WorldGeneratorParameters& p)
      : room_(room), blocks_(blocks), p_(p) {}

  bool inside(FloorPoint point, float wall_clearance_m) const {
    return point.x_m >= wall_clearance_m && point.x_m <= room_.room_width_m - wall_clearance_m &&
           point.y_m >= wall_clearance_m && point.y_m <= room_.room_depth_m - wall_clearance_m;
  }

  bool clear_of_blocks(FloorPoint point, float clearance_m) const {
    return std::none_of(blocks_.begin(), blocks_.end(),
                        [&](const Block& block) { return footprint_meets_disk(block, point, clearance_m); });
  }

  bool good_via(FloorPoint point) const {
    return inside(point, p_.via_wall_clearance_m) && clear_of_blocks(point, p_.via_block_clearance_m);
  }

  /// Every straight stretch of `path` passes leg_block_clearance_m clear of the footprint (its circumscribed
  /// circle) of each block that does not stand at one of the stretch's ends.
  bool clear_path(const std::vector<FloorPoint>& path) const {
    for (std::size_t leg = 0; leg + 1 < path.size(); ++leg) {
      for (const Block& block : blocks_) {
        const FloorPoint centre = centre_of(block);
        if (same_point(centre, path[leg]) || same_point(centre, path[leg + 1])) continue;
        const double circumradius_m = 0.5 * length_m(block.size_x_m, block.size_y_m);
        if (distance_to_segment_m(centre, path[leg], path[leg + 1]) - circumradius_m < p_.leg_block_clearance_m) {
          return false;
        }
      }
    }
    return true;
  }

 private:
  const WorldDescription& room_;
  const std::vector<Block>& blocks_;
  const WorldGeneratorParameters& p_;
};

/// A point `share` of the way from `from` to `to`, `offset_m` to the left of that line (to the right if negative).
FloorPoint beside_line(FloorPoint from, FloorPoint to, double share, double offset_m) {
  const double dx = double{to.x_m} - from.x_m;
  const double dy = double{to.y_m} - from.y_m;
  const double length = length_m(dx, dy);
  const double left_x = -dy / length;
  const double left_y = dx / length;
  return on_grid(from.x_m + share * dx + offset_m * left_x, from.y_m + share * dy + offset_m * left_y);
}

/// The routes P->X and X->P for a drop block X, or nullopt when they break a rule. The way back passes the back
/// via point on the approach point's side of the line P-X, then the approach point; the way out passes the out
/// via point on the other side. Both stay on X's side of the line from P through the approach point.
std::optional<std::array<TeachingRoute, 2>> draw_drop_routes(SplitMix64& random, const Block& pick, const Block& drop,
                                                             FloorPoint approach, const LayoutRules& rules,
                                                             const WorldGeneratorParameters& p) {
  const FloorPoint pick_at = centre_of(pick);
  const FloorPoint drop_at = centre_of(drop);
  const double approach_offset_m = signed_offset_m(approach, pick_at, drop_at);
  if (std::abs(approach_offset_m) < p.approach_off_line_min_m) return std::nullopt;
  const double back_side = approach_offset_m > 0.0 ? 1.0 : -1.0;
  // One draw per statement: the order in which a call's arguments are evaluated differs between compilers.
  const float out_share = draw(random, p.out_via_share_min, p.out_via_share_max);
  const float out_offset_m = draw(random, p.via_offset_min_m, p.via_offset_max_m);
  const float back_share = draw(random, p.back_via_share_min, p.back_via_share_max);
  const float back_offset_m = draw(random, p.via_offset_min_m, p.via_offset_max_m);
  const FloorPoint out_via = beside_line(pick_at, drop_at, out_share, -back_side * out_offset_m);
  const FloorPoint back_via = beside_line(pick_at, drop_at, back_share, back_side * back_offset_m);
  const double drop_side = signed_offset_m(drop_at, pick_at, approach);
  for (const FloorPoint via : {out_via, back_via}) {
    if (!rules.good_via(via) || signed_offset_m(via, pick_at, approach) * drop_side <= 0.0) return std::nullopt;
  }
  if (!rules.clear_path({pick_at, out_via, drop_at}) || !rules.clear_path({drop_at, back_via, approach, pick_at})) {
    return std::nullopt;
  }
  return std::array<TeachingRoute, 2>{TeachingRoute{pick.name, drop.name, {out_via}},
                                      TeachingRoute{drop.name, pick.name, {back_via, approach}}};
}

/// One layout of blocks, start and routes drawn from `random`, or nullopt when it breaks a rule.
std::optional<Layout> draw_layout(SplitMix64& random, const WorldDescription& room, const WorldGeneratorParameters& p) {
  const auto draw_centre = [&] {
    const float x_m = draw(random, p.block_wall_clearance_m, room.room_width_m - p.block_wall_clearance_m);
    const float y_m = draw(random, p.block_wall_clearance_m, room.room_depth_m - p.block_wall_clearance_m);
    return FloorPoint{x_m, y_m};
  };
  Layout layout;
  layout.blocks.push_back(make_block("P", {255, 255, 255}, draw_centre()));
  layout.blocks.push_back(make_block("A", {220, 40, 40}, draw_centre()));
  layout.blocks.push_back(make_block("B", {40, 70, 220}, draw_centre()));
  const Block& pick = layout.blocks[0];
  const double separation_m = p.block_separation_share * std::min(room.room_width_m, room.room_depth_m);
  for (std::size_t first = 0; first < layout.blocks.size(); ++first) {
    for (std::size_t second = first + 1; second < layout.blocks.size(); ++second) {
      if (distance_m(centre_of(layout.blocks[first]), centre_of(layout.blocks[second])) < separation_m) {
        return std::nullopt;
      }
    }
  }

  // The approach point and the start lie on the ray from P toward the room's centre.
  const FloorPoint pick_at = centre_of(pick);
  const FloorPoint room_centre{0.5F * room.room_width_m, 0.5F * room.room_depth_m};
  const double to_centre_m = distance_m(pick_at, room_centre);
  if (to_centre_m < 1e-3) return std::nullopt;  // P at the centre: no side of P faces it
  const double toward_x = (double{room_centre.x_m} - pick_at.x_m) / to_centre_m;
  const double toward_y = (double{room_centre.y_m} - pick_at.y_m) / to_centre_m;
  const FloorPoint approach =
      on_grid(pick_at.x_m + p.approach_distance_m * toward_x, pick_at.y_m + p.approach_distance_m * toward_y);
  const FloorPoint start =
      on_grid(pick_at.x_m + p.start_distance_m * toward_x, pick_at.y_m + p.start_distance_m * toward_y);
  const LayoutRules rules(room, layout.blocks, p);
  if (!rules.good_via(approach) || !rules.inside(start, p.start_wall_clearance_m) ||
      !rules.clear_of_blocks(start, p.start_block_clearance_m) || !rules.clear_path({start, pick_at})) {
    return std::nullopt;
  }
  // A and B on either side of the line from P through the approach point (the draw_drop_routes rule).
  if (signed_offset_m(centre_of(layout.blocks[1]), pick_at, approach) *
          signed_offset_m(centre_of(layout.blocks[2]), pick_at, approach) >= 0.0) {
    return std::nullopt;
  }
  for (std::size_t drop = 1; drop <= 2; ++drop) {
    const auto routes = draw_drop_routes(random, pick, layout.blocks[drop], approach, rules, p);
    if (!routes) return std::nullopt;
    layout.routes.insert(layout.routes.end(), routes->begin(), routes->end());
  }

  // Facing P, on a 0.1 degree grid; radians as the world loader converts the degrees of a file. atan2 is the one
  // maths-library function used: a last-bit difference between libraries would have to fall on a rounding
  // boundary of that grid to change a world.
  const double heading_deg = std::atan2(double{pick_at.y_m} - start.y_m, double{pick_at.x_m} - start.x_m) * 180.0 /
                             std::numbers::pi;
  const float heading_on_grid_deg = static_cast<float>(static_cast<double>(std::lround(heading_deg * 10.0)) / 10.0);
  layout.start = {start.x_m, start.y_m, heading_on_grid_deg * (std::numbers::pi_v<float> / 180.0F)};
  return layout;
}

}  // namespace

WorldGeneration generate_world(std::uint64_t seed, const WorldGeneratorParameters& parameters) {
  if (const std::string problem = parameter_problem(parameters); !problem.empty()) {
    return WorldGeneration("world generator parameters: " + problem);
  }
  SplitMix64 random(seed);
  WorldDescription world;
  world.room_width_m = draw(random, parameters.room_side_min_m, parameters.room_side_max_m);
  world.room_depth_m = draw(random, parameters.room_side_min_m, parameters.room_side_max_m);
  world.wall_height_m = parameters.wall_height_m;
  std::string problem;
  std::optional<std::vector<WallPicture>> pictures = draw_pictures(random, world, parameters, problem);
  if (!pictures) return WorldGeneration("seed " + std::to_string(seed) + ": " + problem);
  world.pictures = std::move(*pictures);

  for (int attempt = 0; attempt < parameters.layout_attempts; ++attempt) {
    if (std::optional<Layout> layout = draw_layout(random, world, parameters)) {
      world.blocks = std::move(layout->blocks);
      world.start = layout->start;
      world.routes = std::move(layout->routes);
      return WorldGeneration(std::move(world));
    }
  }
  return WorldGeneration("seed " + std::to_string(seed) + ": no layout of blocks and routes in a " +
                         number_text(world.room_width_m) + " m x " + number_text(world.room_depth_m) +
                         " m room met the rules in " + std::to_string(parameters.layout_attempts) + " attempts");
}

std::string generated_world_comment(std::uint64_t seed) {
  return "Generated by leash_world_gen --seed " + std::to_string(seed) +
         " (sim/world/world_generator.cpp, its default parameters).\n"
         "Format: docs/world-format.md; what the generator draws: its section \"Generated worlds\".";
}

}  // namespace leash::sim
