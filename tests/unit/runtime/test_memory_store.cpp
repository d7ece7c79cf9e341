// The runtime's memory at start and while running: a missing file starts empty, a corrupt one refuses the start
// and is left byte for byte as it was, temporaries of killed saves are swept, and the autosave thread writes files
// that load back as the network it was given.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <thread>

#include "host/memory_file/network_file.hpp"
#include "host/memory_file/read_file.hpp"
#include "host/runtime/memory_store.hpp"
#include "tests/unit/memory/network_fixture.hpp"
#include "tests/unit/memory/temporary_directory.hpp"

using namespace leash;
using namespace leash::runtime;
using namespace leash::test;

namespace {

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::vector<std::uint8_t> bytes_of(const std::filesystem::path& path) {
  FileBytes file = read_file(path, 1U << 24U);
  REQUIRE(file.status.ok());
  return file.bytes;
}

}  // namespace

TEST_CASE("A missing memory file starts empty and says so") {
  TemporaryDirectory directory;
  auto network = std::make_unique<RuntimeNetwork>();
  const MemoryStartResult result = start_memory(directory / "memory.leash", *network);
  CHECK(result.outcome == MemoryStart::empty);
  CHECK(result.message.find("no file at " + (directory / "memory.leash").string()) != std::string::npos);
  CHECK(network->place_cells.size() == 0);
}

TEST_CASE("A saved memory loads back whole at start") {
  TemporaryDirectory directory;
  auto saved = std::make_unique<RuntimeNetwork>();
  learn(*saved, NetworkRecipe{12, 30, 5, 4});
  REQUIRE(save_memory(directory / "memory.leash", *saved).ok());
  auto loaded = std::make_unique<RuntimeNetwork>();
  const MemoryStartResult result = start_memory(directory / "memory.leash", *loaded);
  CHECK(result.outcome == MemoryStart::loaded);
  CHECK(result.message.find("12 place cells, 5 contexts") != std::string::npos);
  require_same_network(*saved, *loaded);
}

TEST_CASE("A corrupt memory file refuses the start and is left untouched") {
  TemporaryDirectory directory;
  const std::filesystem::path path = directory / "memory.leash";
  auto saved = std::make_unique<RuntimeNetwork>();
  learn(*saved, NetworkRecipe{8, 20, 3, 2});
  REQUIRE(save_memory(path, *saved).ok());
  std::vector<std::uint8_t> bytes = bytes_of(path);
  bytes[bytes.size() / 2] ^= 0x5AU;  // the CRC no longer matches
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  auto network = std::make_unique<RuntimeNetwork>();
  const MemoryStartResult result = start_memory(path, *network);
  CHECK(result.outcome == MemoryStart::refused);
  CHECK(result.message.find("refusing to start") != std::string::npos);
  CHECK(result.message.find(path.string()) != std::string::npos);
  CHECK(network->place_cells.size() == 0);
  CHECK(bytes_of(path) == bytes);

  write_text(path, "not a network");
  CHECK(start_memory(path, *network).outcome == MemoryStart::refused);
  CHECK(bytes_of(path).size() == 13);
}

TEST_CASE("Temporaries of killed saves are swept, and nothing else") {
  TemporaryDirectory directory;
  const std::filesystem::path path = directory / "memory.leash";
  write_text(directory / ".memory.leash.tmp-a1b2c3", "half a save");
  write_text(directory / ".memory.leash.tmp-ZZZZZZ", "another");
  write_text(directory / ".other.leash.tmp-a1b2c3", "another file's temporary");
  write_text(directory / "memory.leash.bak", "a user's backup");
  auto network = std::make_unique<RuntimeNetwork>();
  const MemoryStartResult result = start_memory(path, *network);
  CHECK(result.stale_removed == 2);
  CHECK(result.outcome == MemoryStart::empty);
  std::vector<std::string> left = directory.entries_except("");
  std::sort(left.begin(), left.end());
  CHECK(left == std::vector<std::string>{".other.leash.tmp-a1b2c3", "memory.leash.bak"});
}

TEST_CASE("The autosave thread writes the network it was handed, each accepted request once") {
  TemporaryDirectory directory;
  const std::filesystem::path path = directory / "memory.leash";
  auto network = std::make_unique<RuntimeNetwork>();
  learn(*network, NetworkRecipe{200, 600, 300, 7});
  NetworkSaver saver(path);
  REQUIRE(saver.request(*network));
  // A full network takes milliseconds to write and fsync: the next request comes while it is being written.
  const bool second = saver.request(*network);
  saver.wait_idle();
  CHECK(saver.saves() == (second ? 2U : 1U));
  CHECK(saver.failures() == 0);
  auto loaded = std::make_unique<RuntimeNetwork>();
  REQUIRE(load_network(path, *loaded).ok());
  require_same_network(*network, *loaded);
  CHECK(directory.entries_except("memory.leash").empty());
}

TEST_CASE("A save that cannot be written is counted with its reason, and the thread goes on") {
  TemporaryDirectory directory;
  auto network = std::make_unique<RuntimeNetwork>();
  NetworkSaver saver(directory / "missing-directory" / "memory.leash");
  REQUIRE(saver.request(*network));
  saver.wait_idle();
  CHECK(saver.saves() == 0);
  CHECK(saver.failures() == 1);
  CHECK(saver.last_failure().find("missing-directory") != std::string::npos);
  REQUIRE(saver.request(*network));
  saver.wait_idle();
  CHECK(saver.failures() == 2);
}
