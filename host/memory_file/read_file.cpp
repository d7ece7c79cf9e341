#include "host/memory_file/read_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include "host/memory_file/unique_fd.hpp"

namespace leash {

FileBytes read_file(const std::filesystem::path& path, std::size_t max_bytes) {
  FileBytes result;
  UniqueFd file(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (!file.valid()) {
    result.status = errno_status("open", path.native(), errno);
    return result;
  }
  struct stat info {};
  if (::fstat(file.get(), &info) != 0) {
    result.status = errno_status("stat", path.native(), errno);
    return result;
  }
  if (!S_ISREG(info.st_mode)) {
    result.status = {FileError::io, "read " + path.string() + ": not a regular file"};
    return result;
  }
  const auto size_bytes = static_cast<std::size_t>(info.st_size);
  if (size_bytes > max_bytes) {
    result.status = {FileError::too_big, "read " + path.string() + ": " + std::to_string(size_bytes) +
                                             " bytes, more than the " + std::to_string(max_bytes) + " allowed"};
    return result;
  }
  result.bytes.resize(size_bytes);
  std::size_t filled = 0;
  while (filled < size_bytes) {
    const ssize_t got = ::read(file.get(), result.bytes.data() + filled, size_bytes - filled);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      result.status = errno_status("read", path.native(), errno);
      result.bytes.clear();
      return result;
    }
    if (got == 0) break;  // the file shrank since fstat: return what it holds now
    filled += static_cast<std::size_t>(got);
  }
  result.bytes.resize(filled);
  return result;
}

}  // namespace leash
