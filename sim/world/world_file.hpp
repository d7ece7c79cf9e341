#pragma once
// Reads a world (sim/world/world_description.hpp) from a YAML file; the format is docs/world-format.md. A file is
// checked completely before it is used: a typo, a missing value or a block standing in a wall gives an error
// that names the file, the line and the field, so that a bad world never silently becomes a different one.

#include <string>
#include <utility>
#include <variant>

#include "sim/world/world_description.hpp"

namespace leash::sim {

/// The robot's body fits in a disk of this radius around its centre. Its start pose must keep the disk inside
/// the room and clear of every block, or the physics would begin with the robot inside a wall.
inline constexpr float kRobotClearanceRadiusM = 0.2F;

struct WorldFileError {
  std::string file;     ///< as given: the path, or the source name of parsed text
  int line = 0;         ///< 1-based; 0 when the problem has no line (the file cannot be read)
  std::string field;    ///< the offending value's path, "blocks[2].colour"; empty for YAML syntax errors
  std::string message;

  /// "worlds/x.yaml:14: blocks[2].colour: expected [r, g, b] with 0..255 values"; the line and the field are left
  /// out when there are none.
  std::string describe() const;
};

/// A loaded world, or why there is none.
class WorldLoad {
 public:
  explicit WorldLoad(WorldDescription world) : result_(std::move(world)) {}
  explicit WorldLoad(WorldFileError error) : result_(std::move(error)) {}

  bool ok() const { return std::holds_alternative<WorldDescription>(result_); }
  /// Only when ok() (std::bad_variant_access otherwise).
  const WorldDescription& world() const { return std::get<WorldDescription>(result_); }
  /// Only when !ok() (std::bad_variant_access otherwise).
  const WorldFileError& error() const { return std::get<WorldFileError>(result_); }
  /// error().describe(), or an empty string when the world loaded.
  std::string describe() const { return ok() ? std::string() : error().describe(); }

 private:
  std::variant<WorldDescription, WorldFileError> result_;
};

/// Reads and checks the world file at `path`; picture image files are found relative to its folder. Never throws.
WorldLoad load_world_file(const std::string& path);

/// Parses and checks `yaml_text`. `source_name` names it in errors; picture image files are found relative to
/// `base_directory` (empty: the current directory). In the result, every image_file is that resolved path, so it
/// opens as it is. Angles in the file are degrees; the description holds radians. Never throws.
WorldLoad parse_world(const std::string& yaml_text, const std::string& source_name, const std::string& base_directory);

}  // namespace leash::sim
