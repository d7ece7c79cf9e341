#include "host/memory_file/write_file_atomically.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <string>

#include "host/memory_file/unique_fd.hpp"

namespace leash {

namespace {

constexpr mode_t kFileMode = S_IRUSR | S_IWUSR | S_IRGRP | S_IROTH;

FileStatus write_all(int fd, const std::string& path, std::span<const std::uint8_t> bytes) {
  while (!bytes.empty()) {
    const ssize_t written = ::write(fd, bytes.data(), bytes.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return errno_status("write", path, errno);
    }
    bytes = bytes.subspan(static_cast<std::size_t>(written));
  }
  return {};
}

/// Steps 1 and 2 on the open temporary file; closes it.
FileStatus fill_and_sync(UniqueFd& file, const std::string& path, std::span<const std::uint8_t> bytes) {
  // mkstemp creates the file 0600; the memory is no secret, and tools run by other users may read it.
  if (::fchmod(file.get(), kFileMode) != 0) return errno_status("chmod", path, errno);
  if (FileStatus status = write_all(file.get(), path, bytes); !status.ok()) return status;
  if (::fsync(file.get()) != 0) return errno_status("fsync", path, errno);
  if (file.close() != 0) return errno_status("close", path, errno);
  return {};
}

FileStatus sync_directory(const std::filesystem::path& directory) {
  UniqueFd fd(::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (!fd.valid()) return errno_status("open directory", directory.native(), errno);
  if (::fsync(fd.get()) != 0) return errno_status("fsync directory", directory.native(), errno);
  return {};
}

}  // namespace

FileStatus write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::string temporary = (directory / ("." + path.filename().string() + ".tmp-XXXXXX")).string();
  UniqueFd file(::mkostemp(temporary.data(), O_CLOEXEC));
  if (!file.valid()) return errno_status("create a temporary file in", directory.native(), errno);

  FileStatus status = fill_and_sync(file, temporary, bytes);
  if (status.ok() && ::rename(temporary.c_str(), path.c_str()) != 0) {
    const int rename_errno = errno;
    status = errno_status("rename " + temporary + " to", path.native(), rename_errno);
  }
  if (!status.ok()) {
    ::unlink(temporary.c_str());
    return status;
  }
  return sync_directory(directory);
}

}  // namespace leash
