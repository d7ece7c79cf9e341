#include "host/memory_file/file_status.hpp"

#include <cerrno>
#include <system_error>

namespace leash {

FileStatus errno_status(std::string_view operation, std::string_view path, int errno_value) {
  const FileError kind = errno_value == ENOENT ? FileError::not_found : FileError::io;
  // std::error_code's message is strerror's text without strerror's shared static buffer.
  return {kind, std::string(operation) + " " + std::string(path) + ": " +
                    std::error_code(errno_value, std::generic_category()).message()};
}

}  // namespace leash
