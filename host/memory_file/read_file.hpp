#pragma once
// Reads a whole file into memory, with a size limit checked before anything is allocated, so a wrong path (a
// device, a huge log) cannot exhaust the runtime's memory.

#include <cstddef>
#include <cstdint>
#include <filesystem>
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

}  // namespace leash
