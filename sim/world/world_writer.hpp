#pragma once
// Writes a world (sim/world/world_description.hpp) as a version-1 world file (docs/world-format.md), laid out like
// sim/worlds/fig4.yaml: one line per picture, block and route. load_world_file reads it back as the same
// description: every value is written, defaults included; a length as the shortest decimal that reads back as
// the same float; an angle in degrees (the description holds radians) with the fewest decimal places that read
// back as the same radians. Converting to degrees and back rounds twice, so for the odd angle no decimal does:
// that one reads back within an ulp or two (about 1e-7 rad).

#include <string>
#include <system_error>

#include "sim/world/world_description.hpp"

namespace leash::sim {

/// The text of the world file. `comment`, when not empty, comes first, each of its lines turned into a "# " line:
/// what made the world. Names and image files that YAML would not read back as the same text unquoted are
/// double-quoted. An image_file is written as held: the loader resolves it against the folder of the file it
/// reads, so a description whose image files are relative to another folder needs absolute paths.
std::string world_file_text(const WorldDescription& world, const std::string& comment = {});

/// Writes world_file_text(world, comment) to `path`, replacing any file there. Returns the system's reason when the
/// file cannot be created or written (a missing folder, no permission, a full disk); an empty error_code otherwise.
std::error_code write_world_file(const std::string& path, const WorldDescription& world,
                                 const std::string& comment = {});

}  // namespace leash::sim
