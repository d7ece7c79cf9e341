// write_file_atomically and read_file: the content is replaced whole or not at all, and every failure is a
// status whose message names the path and the reason.
#include <catch2/catch.hpp>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "host/memory_file/read_file.hpp"
#include "host/memory_file/write_file_atomically.hpp"
#include "tests/unit/memory/temporary_directory.hpp"

using namespace leash;
using leash::test::TemporaryDirectory;

namespace {

std::vector<std::uint8_t> pattern_bytes(std::size_t size, std::uint8_t seed) {
  std::vector<std::uint8_t> bytes(size);
  for (std::size_t i = 0; i < size; ++i) bytes[i] = static_cast<std::uint8_t>(seed + i * 7);
  return bytes;
}

std::vector<std::uint8_t> content_of(const std::filesystem::path& path) {
  const FileBytes file = read_file(path, 1U << 20U);
  REQUIRE(file.status.ok());
  return file.bytes;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("An atomic write creates, then replaces, the file and leaves no temporary") {
  TemporaryDirectory directory;
  const std::filesystem::path path = directory / "memory.bin";
  const std::vector<std::uint8_t> first = pattern_bytes(1000, 1);
  const std::vector<std::uint8_t> second = pattern_bytes(10, 2);

  REQUIRE(write_file_atomically(path, first).ok());
  CHECK(content_of(path) == first);
  REQUIRE(write_file_atomically(path, second).ok());
  CHECK(content_of(path) == second);
  REQUIRE(write_file_atomically(path, {}).ok());
  CHECK(content_of(path).empty());
  CHECK(directory.entries_except("memory.bin").empty());

  struct stat info {};
  REQUIRE(::stat(path.c_str(), &info) == 0);
  CHECK((info.st_mode & 0777U) == 0644U);
}

TEST_CASE("An atomic write into a missing directory fails and says why") {
  TemporaryDirectory directory;
  const std::filesystem::path path = directory / "missing" / "memory.bin";
  const FileStatus status = write_file_atomically(path, pattern_bytes(10, 1));
  CHECK(status.error == FileError::not_found);
  CHECK(contains(status.message, (directory / "missing").string()));
  CHECK(contains(status.message, "No such file or directory"));
  CHECK(directory.entries_except("").empty());
}

TEST_CASE("An atomic write onto a directory fails, leaves it alone and removes its temporary") {
  TemporaryDirectory directory;
  const std::filesystem::path path = directory / "memory.bin";
  std::filesystem::create_directory(path);
  const FileStatus status = write_file_atomically(path, pattern_bytes(10, 1));
  CHECK(status.error == FileError::io);
  CHECK(contains(status.message, path.string()));
  CHECK(contains(status.message, "Is a directory"));
  CHECK(std::filesystem::is_directory(path));
  CHECK(directory.entries_except("memory.bin").empty());
}

TEST_CASE("A write that fails halfway leaves the existing file as it was") {
  TemporaryDirectory directory;
  const std::filesystem::path path = directory / "memory.bin";
  const std::vector<std::uint8_t> original = pattern_bytes(100, 3);
  REQUIRE(write_file_atomically(path, original).ok());

  // A file-size limit makes write() fail with EFBIG after 4 KiB, as a full disk would, even for root. It is set
  // in a child so that the test process keeps its own limits.
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(2);
    const FileStatus status = write_file_atomically(path, pattern_bytes(64 * 1024, 4));
    ::_exit(!status.ok() && contains(status.message, "File too large") ? 0 : 1);
  }
  int wait_status = 0;
  REQUIRE(::waitpid(child, &wait_status, 0) == child);
  REQUIRE(WIFEXITED(wait_status));
  CHECK(WEXITSTATUS(wait_status) == 0);
  CHECK(content_of(path) == original);
  CHECK(directory.entries_except("memory.bin").empty());
}

TEST_CASE("read_file tells a missing file, a file too big and a directory apart") {
  TemporaryDirectory directory;
  const std::filesystem::path path = directory / "memory.bin";

  const FileBytes missing = read_file(path, 100);
  CHECK(missing.status.error == FileError::not_found);
  CHECK(contains(missing.status.message, path.string()));

  REQUIRE(write_file_atomically(path, pattern_bytes(101, 5)).ok());
  const FileBytes too_big = read_file(path, 100);
  CHECK(too_big.status.error == FileError::too_big);
  CHECK(contains(too_big.status.message, "101 bytes"));
  CHECK(too_big.bytes.empty());
  CHECK(read_file(path, 101).bytes == pattern_bytes(101, 5));

  const FileBytes not_a_file = read_file(directory.path(), 100);
  CHECK(not_a_file.status.error == FileError::io);
  CHECK(contains(not_a_file.status.message, "not a regular file"));
}
