#pragma once
// Whole-file reading for the world loader and the PGM reader.

#include <optional>
#include <string>

namespace leash::sim {

/// Every byte of the file at `path`, or nullopt when it cannot be opened or read.
std::optional<std::string> read_file_bytes(const std::string& path);

}  // namespace leash::sim
