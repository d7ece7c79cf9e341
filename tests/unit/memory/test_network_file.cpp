// save_network / load_network: a load that fails for any reason leaves the running network untouched and says
// which file and why.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "host/memory_file/network_file.hpp"
#include "tests/support/small_capacity.hpp"
#include "tests/unit/memory/network_fixture.hpp"
#include "tests/unit/memory/temporary_directory.hpp"

using namespace leash;
using namespace leash::test;
using Small = Network<SmallCapacity>;

namespace {

const NetworkRecipe kSavedRecipe{6, 12, 3, 1};
const NetworkRecipe kRunningRecipe{5, 10, 4, 2};

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// Loads `path` into a running network and checks the error kind, that the message names the path and `reason`,
/// and that the network did not change.
void expect_load_fails(const std::filesystem::path& path, FileError error, const std::string& reason) {
  Small running;
  learn(running, kRunningRecipe);
  const std::vector<std::uint8_t> before = encode_to_bytes(running);
  const FileStatus status = load_network(path, running);
  CHECK(status.error == error);
  CHECK(contains(status.message, path.string()));
  CHECK(contains(status.message, reason));
  CHECK(encode_to_bytes(running) == before);
}

}  // namespace

TEST_CASE("A saved network loads back identical") {
  TemporaryDirectory directory;
  const std::filesystem::path path = directory / "network.bin";
  Small saved;
  learn(saved, kSavedRecipe);
  REQUIRE(save_network(path, saved).ok());
  Small loaded;
  learn(loaded, kRunningRecipe);
  const FileStatus status = load_network(path, loaded);
  REQUIRE(status.ok());
  CHECK(status.message.empty());
  require_same_network(saved, loaded);
}

TEST_CASE("A load that fails leaves the network untouched and names the file and the reason") {
  TemporaryDirectory directory;
  const std::filesystem::path path = directory / "network.bin";
  Small saved;
  learn(saved, kSavedRecipe);
  std::vector<std::uint8_t> bytes = encode_to_bytes(saved);

  SECTION("missing") { expect_load_fails(path, FileError::not_found, "No such file or directory"); }
  SECTION("corrupted") {
    bytes[bytes.size() / 2] ^= 0x10U;
    REQUIRE(write_file_atomically(path, bytes).ok());
    expect_load_fails(path, FileError::rejected, "CRC");
  }
  SECTION("truncated") {
    bytes.resize(bytes.size() - 1);
    REQUIRE(write_file_atomically(path, bytes).ok());
    expect_load_fails(path, FileError::rejected, "truncated");
  }
  SECTION("larger than any network of this build") {
    bytes.resize(max_encoded_size<SmallCapacity> + 1);
    REQUIRE(write_file_atomically(path, bytes).ok());
    expect_load_fails(path, FileError::too_big, "more than");
  }
  SECTION("a directory") {
    std::filesystem::create_directory(path);
    expect_load_fails(path, FileError::io, "not a regular file");
  }
}

TEST_CASE("A network that would not load back is not saved over the last good file") {
  TemporaryDirectory directory;
  const std::filesystem::path path = directory / "network.bin";
  Small network;
  learn(network, kSavedRecipe);
  REQUIRE(save_network(path, network).ok());
  const std::vector<std::uint8_t> good = encode_to_bytes(network);

  network.couples.restore(0, std::numeric_limits<float>::quiet_NaN(), kNone);
  const FileStatus status = save_network(path, network);
  CHECK(status.error == FileError::rejected);
  CHECK(contains(status.message, path.string()));
  CHECK(read_file(path, good.size()).bytes == good);
}
