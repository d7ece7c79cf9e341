#pragma once
// Replaces a file so that, whatever happens meanwhile (a crash, kill -9, a power cut), the path afterwards holds
// either the complete old content or the complete new content, never a mix or a truncation:
//   1. write a temporary file in the target's directory (rename is atomic only within one file system),
//   2. fsync it, so that its data is on disk before any name points at it,
//   3. rename it over the target,
//   4. fsync the directory, so that the rename itself survives a power cut.
// A failure before step 3 removes the temporary file and leaves the target as it was. A crash before step 3 can
// leave a temporary ".<name>.tmp-XXXXXX" behind: it is never read, never collides with a later write (mkstemp
// picks a fresh name each time) and can be deleted at any time.

#include <cstdint>
#include <filesystem>
#include <span>

#include "host/memory_file/file_status.hpp"

namespace leash {

/// The file gets mode 0644. A failure of step 4 is reported, though the target then already holds the new content.
[[nodiscard]] FileStatus write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

}  // namespace leash
