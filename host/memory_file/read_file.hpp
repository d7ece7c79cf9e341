#pragma once
// Reads a whole file into memory, with a size limit checked before anything is allocated, so a wrong path (a
// device, a huge log) cannot exhaust the memory. The one whole-file reader of the project: memory files, configs,
// world files and textures.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "host/memory_file/file_status.hpp"

namespace leash {

struct FileBytes {
  FileStatus status;
  std::vector<std::uint8_t> bytes;  ///< the content when status is ok, else empty
};

/// not_found when the file does not exist, too_big when it holds more than `max_bytes`, io for anything else
/// (not a regular file, a read error).
[[nodiscard]] FileBytes read_file(const std::filesystem::path& path, std::size_t max_bytes);

/// The bytes as text, for the readers that parse it (world YAML, PGM headers, Cyclone's XML).
inline std::string as_text(const FileBytes& file) { return {file.bytes.begin(), file.bytes.end()}; }

}  // namespace leash
