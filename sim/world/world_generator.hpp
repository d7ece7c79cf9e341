#pragma once
// A family of pick-and-place worlds drawn from a seed, so that learning can be measured on many rooms rather than
// on sim/worlds/fig4.yaml alone. Each world is laid out like fig4.yaml: a rectangular room with pictures on every
// wall, the blocks P, A and B well apart, the robot starting in front of P and facing it, and the teacher's four
// routes with each way out kept apart from its way back (docs/world-format.md, "Generated worlds").
//
// The same seed gives the same world on every platform: every number is drawn with SplitMix64's integer-only
// in_range, lengths on a 1 mm grid and the start heading on a 0.1 degree grid, so a written world reads like a
// hand-made one and reads back as the same floats.

#include <cstdint>
#include <string>
#include <utility>
#include <variant>

#include "sim/world/world_description.hpp"

namespace leash::sim {

struct WorldGeneratorParameters {
  // ---- the room ----
  /// Width and depth are drawn independently in this range: from about the smallest room in which three blocks
  /// stand well apart with space to turn around each, to half again the 6 m of fig4.yaml.
  float room_side_min_m = 4.0F;
  float room_side_max_m = 9.0F;
  float wall_height_m = 1.5F;  ///< as fig4.yaml: above the camera (0.3 m) and every picture

  // ---- the pictures ----
  /// How many pictures the four walls carry together; each goes to a wall with a chance proportional to the
  /// wall's length, so a long wall carries more.
  int pictures_min = 10;
  int pictures_max = 20;
  /// Sizes and heights about fig4.yaml's. The smallest width and the gap decide how many pictures a wall holds:
  /// a 4 m wall 5, so that even the smallest room takes pictures_max.
  float picture_width_min_m = 0.5F;
  float picture_width_max_m = 1.3F;
  float picture_height_min_m = 0.6F;
  float picture_height_max_m = 0.95F;
  /// Lower edges at or above the camera's height (0.3 m), as in fig4.yaml, so the camera sees every picture.
  float picture_bottom_min_m = 0.3F;
  float picture_bottom_max_m = 0.5F;  ///< with picture_height_max_m: tops at most 1.45 m, under the 1.5 m walls
  /// Bare wall kept between two pictures and at each corner: without it neighbouring pictures would read as one
  /// and places along a wall would see more alike panoramas.
  float picture_gap_min_m = 0.2F;

  // ---- the blocks P, A, B (as fig4.yaml: 0.3 m x 0.3 m x 0.25 m, lower than the camera) ----
  /// Least distance from a block's centre to every wall: space for the robot (0.2 m radius) to turn around it.
  float block_wall_clearance_m = 0.9F;
  /// Least distance between two blocks' centres, as a share of the room's smaller side: blocks well apart, so that
  /// each leg is a stretch of driving and not a turn on the spot.
  float block_separation_share = 0.4F;

  // ---- the teacher's routes ----
  /// The approach point where both ways back meet, this far in front of P on the room-centre side (fig4.yaml's
  /// (3.0, 3.6), 1.4 m south of P): the robot arrives at P from the same direction whatever it dropped.
  float approach_distance_m = 1.4F;
  /// The approach point is at least this far from the straight line from P to either drop block, and A and B lie
  /// on opposite sides of the line from P through it: at P the robot turns one way for A and the other for B, the
  /// routes of A and of B never cross, and the way back to P does not run along the way out.
  float approach_off_line_min_m = 0.4F;
  /// Where the way out leaves the straight line P-X (X a drop block): at this share of the way from P ...
  float out_via_share_min = 0.3F;
  float out_via_share_max = 0.55F;
  /// ... and where the way back does, on the approach point's side (fig4.yaml: 0.3-0.53 out, 0.63-0.64 back).
  float back_via_share_min = 0.5F;
  float back_via_share_max = 0.7F;
  /// How far each via point lies to the side of the line P-X (fig4.yaml: 0.6-1.2 m), so the two ways are about
  /// 1-2 m apart halfway.
  float via_offset_min_m = 0.5F;
  float via_offset_max_m = 1.0F;
  /// Via points (and the approach point) stay this far from every wall and from every block's footprint,
  /// comfortably more than the loader's 0.2 m.
  float via_wall_clearance_m = 0.6F;
  float via_block_clearance_m = 0.6F;
  /// Every straight stretch of a route (and the first drive from the start to P) passes at least this far from
  /// the footprint of each block it neither starts nor ends at, so the teacher need not detour round one.
  float leg_block_clearance_m = 0.5F;

  // ---- where the robot starts ----
  /// On the line from P through the approach point, this far from P, facing P: like fig4.yaml's start, 2 m in
  /// front of P, from where the first drive to P arrives as every way back does.
  float start_distance_m = 2.0F;
  float start_wall_clearance_m = 0.6F;
  /// Least distance from the start to every block's footprint; the loader requires 0.2 m.
  float start_block_clearance_m = 1.0F;

  /// Layouts of blocks, start and routes drawn whole before giving up, so that the one kept is drawn evenly among
  /// those that meet every rule above. Few do in the smallest rooms: about one in 45,000 at 4 m x 4 m (one in
  /// 1000 at 4.6 m x 4.6 m, one in 230 at 5 m x 5 m), most failing the blocks' separation. An attempt takes about
  /// 0.2 us, so 10^6 of them take 0.2 s and leave a 4 m x 4 m room without a layout once in some 10^9 seeds.
  int layout_attempts = 1'000'000;
};

/// A generated world, or why none could be drawn.
class WorldGeneration {
 public:
  explicit WorldGeneration(WorldDescription world) : result_(std::move(world)) {}
  explicit WorldGeneration(std::string error) : result_(std::move(error)) {}

  bool ok() const { return std::holds_alternative<WorldDescription>(result_); }
  /// Only when ok() (std::bad_variant_access otherwise).
  const WorldDescription& world() const { return std::get<WorldDescription>(result_); }
  /// Why no world was drawn: parameters that cannot be met ("the walls of a 4 m x 4 m room hold at most 20
  /// pictures"), or no layout within layout_attempts. Empty when ok().
  std::string error() const { return ok() ? std::string() : std::get<std::string>(result_); }

 private:
  std::variant<WorldDescription, std::string> result_;
};

/// The world of `seed`: a room, its pictures (each with its own art seed), the blocks P (white), A (red) and B
/// (blue), the robot's start, and the routes P->A, A->P, P->B, B->P. A world drawn is one load_world_file
/// accepts. Never throws.
WorldGeneration generate_world(std::uint64_t seed, const WorldGeneratorParameters& parameters = {});

/// The comment a file of generate_world(seed) with the default parameters starts with: the generator and the seed,
/// enough to make it again.
std::string generated_world_comment(std::uint64_t seed);

}  // namespace leash::sim
