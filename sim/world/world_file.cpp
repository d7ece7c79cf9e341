#include "sim/world/world_file.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <numbers>
#include <optional>
#include <vector>

#include "host/config/yaml_fields.hpp"
#include "sim/world/block_footprint.hpp"
#include "host/memory_file/read_file.hpp"
#include "sim/world/textures.hpp"

namespace leash::sim {
namespace {

// The strict YAML reader the runtime's config shares (host/config/yaml_fields.hpp).
using config::Field;
using config::FieldError;
using config::Mapping;
using config::load_single_document;
using config::line_of;
using config::number_text;
using config::plain_integer;
using config::read_integer;
using config::read_number;
using config::read_sequence;
using config::read_text;
using config::read_unsigned;
using config::reject;

constexpr std::int64_t kFormatVersion = 1;
/// fig4.yaml is 4 kB; a generated world of 20 pictures is under 10 kB. A file of a megabyte is not a world file.
constexpr std::size_t kMaxWorldFileBytes = 1U << 20U;
/// Larger rooms are not wrong in principle, but a 6 m room typed as 600 is far likelier than a 600 m hall.
constexpr float kLargestLengthM = 100.0F;
/// Beyond a full turn either way, a heading is more likely radians or a typo than a deliberate angle.
constexpr float kLargestAngleDeg = 360.0F;

// ---- values -------------------------------------------------------------------------------------------------

std::string metres(float value) { return number_text(value) + " m"; }

/// A length in (0, largest_m].
float read_length(const Field& field, float largest_m) {
  const float value = read_number(field);
  if (!(value > 0.0F && value <= largest_m)) {
    reject(field, "must be > 0 and <= " + metres(largest_m) + ", found " + number_text(value));
  }
  return value;
}

float read_non_negative(const Field& field) {
  const float value = read_number(field);
  if (value < 0.0F) reject(field, "must be >= 0, found " + number_text(value));
  return value;
}

/// Degrees in the file, radians in the description.
float read_angle_rad(const Field& field) {
  const float degrees = read_number(field);
  if (degrees < -kLargestAngleDeg || degrees > kLargestAngleDeg) {
    reject(field, "must be within -360..360 degrees, found " + number_text(degrees));
  }
  return degrees * (std::numbers::pi_v<float> / 180.0F);
}

/// A share of rounds in [0, 1].
float read_share(const Field& field) {
  const float value = read_number(field);
  if (!(value >= 0.0F && value <= 1.0F)) reject(field, "must be within 0..1, found " + number_text(value));
  return value;
}

std::uint8_t read_gray(const Field& field) { return static_cast<std::uint8_t>(read_integer(field, 0, 255)); }

RgbColour read_colour(const Field& field) {
  const std::string expected = "expected [r, g, b] with 0..255 values";
  if (!field.node.IsSequence() || field.node.size() != 3) reject(field, expected);
  std::array<std::uint8_t, 3> channels{};
  for (std::size_t channel = 0; channel < channels.size(); ++channel) {
    const std::optional<std::int64_t> value = plain_integer(field.node[channel]);
    if (!value || *value < 0 || *value > 255) reject(field, expected);
    channels[channel] = static_cast<std::uint8_t>(*value);
  }
  return {channels[0], channels[1], channels[2]};
}

struct WallName {
  std::string_view name;
  Wall wall;
};
constexpr std::array<WallName, 4> kWallNames = {
    {{"south", Wall::south}, {"east", Wall::east}, {"north", Wall::north}, {"west", Wall::west}}};

Wall read_wall(const Field& field) {
  const std::string name = read_text(field);
  for (const WallName& candidate : kWallNames) {
    if (candidate.name == name) return candidate.wall;
  }
  reject(field, "expected south, east, north or west, found '" + name + "'");
}

std::string wall_name(Wall wall) { return std::string(kWallNames[static_cast<std::size_t>(wall)].name); }

float wall_length_m(Wall wall, const WorldDescription& world) {
  return wall == Wall::south || wall == Wall::north ? world.room_width_m : world.room_depth_m;
}

// ---- sections -----------------------------------------------------------------------------------------------

void read_room(const Field& field, WorldDescription& world) {
  const Mapping room(field, {"width_m", "depth_m", "wall_height_m", "wall_gray", "floor_gray", "ceiling_gray"});
  world.room_width_m = read_length(room.required("width_m"), kLargestLengthM);
  world.room_depth_m = read_length(room.required("depth_m"), kLargestLengthM);
  world.wall_height_m = read_length(room.required("wall_height_m"), kLargestLengthM);
  if (const auto gray = room.optional("wall_gray")) world.wall_gray = read_gray(*gray);
  if (const auto gray = room.optional("floor_gray")) world.floor_gray = read_gray(*gray);
  if (const auto gray = room.optional("ceiling_gray")) world.ceiling_gray = read_gray(*gray);
}

/// A coordinate where the robot may stand: its clearance disk inside [0, extent_m].
float read_robot_coordinate(const Field& field, float extent_m) {
  const float value = read_number(field);
  const float low = kRobotClearanceRadiusM;
  const float high = extent_m - kRobotClearanceRadiusM;
  if (!(value >= low && value <= high)) {
    reject(field, "must be within " + number_text(low) + ".." + metres(high) + " (the room, less the robot's " +
                      metres(kRobotClearanceRadiusM) + " clearance), found " + number_text(value));
  }
  return value;
}

RobotStart read_start(const Field& field, const WorldDescription& world) {
  const Mapping start(field, {"x_m", "y_m", "heading_deg"});
  RobotStart result;
  result.x_m = read_robot_coordinate(start.required("x_m"), world.room_width_m);
  result.y_m = read_robot_coordinate(start.required("y_m"), world.room_depth_m);
  result.heading_rad = read_angle_rad(start.required("heading_deg"));
  return result;
}

/// Checks that [start, start + size] fits in [0, limit]: `size_field` is blamed when the size alone is too big,
/// `start_field` otherwise.
void check_span(const Field& start_field, const Field& size_field, float start, float size, float limit,
                const std::string& where) {
  if (size > limit + kContactToleranceM) reject(size_field, "is larger than " + where);
  if (start + size > limit + kContactToleranceM) {
    reject(start_field, "the picture spans " + number_text(start) + ".." + metres(start + size) + ", past " + where);
  }
}

bool intervals_overlap(float first_start, float first_size, float second_start, float second_size) {
  return first_start + first_size > second_start + kContactToleranceM &&
         second_start + second_size > first_start + kContactToleranceM;
}

std::string resolved_path(const std::string& base_directory, const std::string& file) {
  if (base_directory.empty()) return file;
  return (std::filesystem::path(base_directory) / file).lexically_normal().string();
}

/// A picture, checked against the room and against the pictures read before it.
WallPicture read_picture(const Field& field, const WorldDescription& world, const std::string& base_directory) {
  const Mapping map(field, {"wall", "along_m", "width_m", "bottom_m", "height_m", "seed", "image_file"});
  WallPicture picture;
  picture.wall = read_wall(map.required("wall"));
  const Field along = map.required("along_m");
  const Field width = map.required("width_m");
  const Field bottom = map.required("bottom_m");
  const Field height = map.required("height_m");
  picture.along_m = read_non_negative(along);
  picture.width_m = read_length(width, kLargestLengthM);
  picture.bottom_m = read_non_negative(bottom);
  picture.height_m = read_length(height, kLargestLengthM);
  const float length_m = wall_length_m(picture.wall, world);
  check_span(along, width, picture.along_m, picture.width_m, length_m,
             "the " + wall_name(picture.wall) + " wall's length (" + metres(length_m) + ")");
  check_span(bottom, height, picture.bottom_m, picture.height_m, world.wall_height_m,
             "the wall height (" + metres(world.wall_height_m) + ")");

  const std::optional<Field> seed = map.optional("seed");
  const std::optional<Field> image_file = map.optional("image_file");
  if (seed && image_file) reject(*image_file, "give a seed or an image_file, not both");
  if (!seed && !image_file) reject(field, "a picture needs a seed or an image_file");
  if (seed) {
    picture.seed = read_unsigned(*seed);
  } else {
    picture.image_file = resolved_path(base_directory, read_text(*image_file));
    // Read once now, so that a bad image is reported with its line here rather than when a renderer needs it.
    try {
      load_pgm(picture.image_file);
    } catch (const std::exception& problem) {
      reject(*image_file, problem.what());
    }
  }

  for (std::size_t earlier = 0; earlier < world.pictures.size(); ++earlier) {
    const WallPicture& other = world.pictures[earlier];
    if (other.wall == picture.wall && intervals_overlap(picture.along_m, picture.width_m, other.along_m, other.width_m) &&
        intervals_overlap(picture.bottom_m, picture.height_m, other.bottom_m, other.height_m)) {
      reject(field, "overlaps pictures[" + std::to_string(earlier) + "] on the " + wall_name(picture.wall) + " wall");
    }
  }
  return picture;
}

/// Checks that the footprint lies in the room, blaming the x_m or the y_m field for the axis it sticks out on.
void check_inside_room(const Block& block, const Field& x, const Field& y, const WorldDescription& world) {
  const auto corners = footprint_corners(block);
  const auto check_axis = [&corners](const Field& field, const char* axis, float FloorPoint::*coordinate,
                                     float extent_m) {
    const auto [lowest, highest] = std::minmax_element(
        corners.begin(), corners.end(),
        [coordinate](const FloorPoint& a, const FloorPoint& b) { return a.*coordinate < b.*coordinate; });
    const float low = (*lowest).*coordinate;
    const float high = (*highest).*coordinate;
    if (low < -kContactToleranceM || high > extent_m + kContactToleranceM) {
      reject(field, std::string("the block's footprint spans ") + axis + " = " + number_text(low) + ".." +
                        metres(high) + ", outside the room (0.." + metres(extent_m) + ")");
    }
  };
  check_axis(x, "x", &FloorPoint::x_m, world.room_width_m);
  check_axis(y, "y", &FloorPoint::y_m, world.room_depth_m);
}

/// A block, checked against the room, the robot's start and the blocks read before it.
Block read_block(const Field& field, const WorldDescription& world) {
  const Mapping map(field,
                    {"name", "colour", "x_m", "y_m", "size_x_m", "size_y_m", "height_m", "yaw_deg", "presence"});
  Block block;
  const Field name = map.required("name");
  block.name = read_text(name);
  block.colour = read_colour(map.required("colour"));
  const Field x = map.required("x_m");
  const Field y = map.required("y_m");
  block.x_m = read_number(x);
  block.y_m = read_number(y);
  if (const auto size = map.optional("size_x_m")) block.size_x_m = read_length(*size, kLargestLengthM);
  if (const auto size = map.optional("size_y_m")) block.size_y_m = read_length(*size, kLargestLengthM);
  block.height_m = read_length(map.required("height_m"), world.wall_height_m);
  if (const auto yaw = map.optional("yaw_deg")) block.yaw_rad = read_angle_rad(*yaw);
  if (const auto presence = map.optional("presence")) block.presence = read_share(*presence);

  check_inside_room(block, x, y, world);

  if (footprint_meets_disk(block, {world.start.x_m, world.start.y_m}, kRobotClearanceRadiusM)) {
    reject(field, "stands within " + metres(kRobotClearanceRadiusM) + " of the robot's start (" +
                      number_text(world.start.x_m) + ", " + number_text(world.start.y_m) + ")");
  }
  for (std::size_t earlier = 0; earlier < world.blocks.size(); ++earlier) {
    const Block& other = world.blocks[earlier];
    if (other.name == block.name) {
      reject(name, "duplicate block name (also blocks[" + std::to_string(earlier) + "])");
    }
    if (footprints_overlap(block, other)) {
      reject(field, "overlaps blocks[" + std::to_string(earlier) + "] (\"" + other.name + "\")");
    }
  }
  return block;
}

/// The name of a block already read.
std::string read_block_name(const Field& field, const WorldDescription& world) {
  std::string name = read_text(field);
  if (world.block(name) == nullptr) reject(field, "names no block (\"" + name + "\")");
  return name;
}

/// A via point: inside the room with the robot's clearance, and not on a block.
FloorPoint read_via_point(const Field& field, const WorldDescription& world) {
  const Mapping map(field, {"x_m", "y_m"});
  FloorPoint point;
  point.x_m = read_robot_coordinate(map.required("x_m"), world.room_width_m);
  point.y_m = read_robot_coordinate(map.required("y_m"), world.room_depth_m);
  for (const Block& block : world.blocks) {
    if (footprint_meets_disk(block, point, kRobotClearanceRadiusM)) {
      reject(field, "lies within " + metres(kRobotClearanceRadiusM) + " of block \"" + block.name + "\"");
    }
  }
  return point;
}

/// A teaching route between two distinct blocks, given at most once for each ordered pair.
TeachingRoute read_route(const Field& field, const WorldDescription& world) {
  const Mapping map(field, {"from", "to", "via"});
  TeachingRoute route;
  route.from = read_block_name(map.required("from"), world);
  const Field to = map.required("to");
  route.to = read_block_name(to, world);
  if (route.to == route.from) reject(to, "a route must lead to another block than it starts from");
  if (world.route(route.from, route.to) != nullptr) {
    reject(field, "a second route from " + route.from + " to " + route.to);
  }
  for (const Field& point : read_sequence(map.required("via"))) route.via.push_back(read_via_point(point, world));
  return route;
}

WorldDescription read_world(const YAML::Node& root, const std::string& base_directory) {
  const Mapping top({root, "", line_of(root, 1)}, {"version", "room", "robot_start", "pictures", "blocks", "routes"});
  const Field version = top.required("version");
  if (plain_integer(version.node) != kFormatVersion) {
    reject(version, "this program reads world format version " + std::to_string(kFormatVersion));
  }
  WorldDescription world;
  read_room(top.required("room"), world);
  world.start = read_start(top.required("robot_start"), world);
  if (const auto pictures = top.optional("pictures")) {
    for (const Field& picture : read_sequence(*pictures)) world.pictures.push_back(read_picture(picture, world, base_directory));
  }
  if (const auto blocks = top.optional("blocks")) {
    for (const Field& block : read_sequence(*blocks)) world.blocks.push_back(read_block(block, world));
  }
  if (const auto routes = top.optional("routes")) {
    for (const Field& route : read_sequence(*routes)) world.routes.push_back(read_route(route, world));
  }
  return world;
}

WorldLoad failure(const std::string& file, int line, const std::string& field, const std::string& message) {
  return WorldLoad(WorldFileError{file, line, field, message});
}

}  // namespace

std::string WorldFileError::describe() const {
  std::string text = file;
  if (line > 0) text += ":" + std::to_string(line);
  text += ": ";
  if (!field.empty()) text += field + ": ";
  return text + message;
}

WorldLoad parse_world(const std::string& yaml_text, const std::string& source_name, const std::string& base_directory) {
  try {
    return WorldLoad(read_world(load_single_document(yaml_text), base_directory));
  } catch (const FieldError& error) {
    return failure(source_name, error.line, error.field, error.message);
  } catch (const YAML::Exception& error) {
    return failure(source_name, error.mark.is_null() ? 0 : error.mark.line + 1, "", error.msg);
  } catch (const std::exception& error) {
    return failure(source_name, 0, "", error.what());
  }
}

WorldLoad load_world_file(const std::string& path) {
  const FileBytes file = read_file(path, kMaxWorldFileBytes);
  if (!file.status.ok()) return failure(path, 0, "", "cannot read the world file (" + file.status.message + ")");
  return parse_world(as_text(file), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace leash::sim
