#pragma once
// The outcome of a host file operation. Failures are values, never exceptions: the runtime decides whether a
// missing memory means "first boot" and a corrupt one means "alarm".

#include <cstdint>
#include <string>
#include <string_view>

namespace leash {

enum class FileError : std::uint8_t {
  none,
  not_found,  ///< the file (or a directory on its path) does not exist
  too_big,    ///< larger than the caller's limit
  io,         ///< any other system-call failure; the message carries the errno text
  rejected,   ///< the file was read but its content was refused (load_network: the codec's reason)
};

struct FileStatus {
  FileError error = FileError::none;
  /// Empty on success; otherwise names the operation, the path and the reason.
  std::string message;

  bool ok() const { return error == FileError::none; }
};

/// A failed system call: the kind follows errno (ENOENT is not_found) and the message reads
/// "<operation> <path>: <strerror(errno_value)>". The views make the arguments allocation-free, so that passing
/// `errno` directly reads it before anything else can change it.
FileStatus errno_status(std::string_view operation, std::string_view path, int errno_value);

}  // namespace leash
