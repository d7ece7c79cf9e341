// A process killed (SIGKILL) at any moment of a save leaves a file that loads as the old or the new network,
// never as a broken one, and whatever temporaries it leaves do not disturb later saves and loads.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <thread>
#include <vector>

#include "host/memory_file/network_file.hpp"
#include "tests/support/small_capacity.hpp"
#include "tests/unit/memory/network_fixture.hpp"
#include "tests/unit/memory/temporary_directory.hpp"

using namespace leash;
using namespace leash::test;
using Small = Network<SmallCapacity>;

namespace {

constexpr int kKills = 30;
/// A child saves for kMinSavingTime plus up to kSavingTimeSpread before it is killed: under 100 ms per kill.
constexpr std::chrono::microseconds kMinSavingTime{1'000};
constexpr std::chrono::microseconds kSavingTimeSpread{90'000};
/// A child that outlives its test (the parent crashed) dies on its own.
constexpr unsigned kChildLifetimeLimit_s = 10;

[[noreturn]] void save_alternately_forever(const std::filesystem::path& path, const Small& a, const Small& b) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  ::alarm(kChildLifetimeLimit_s);
  for (;;) {
    // A failed save ends the child with an exit code, which the parent reports: it expects death by SIGKILL.
    if (!save_network(path, a).ok() || !save_network(path, b).ok()) ::_exit(1);
  }
}

}  // namespace

TEST_CASE("A save killed at any moment leaves a file that loads as one of the two networks") {
  TemporaryDirectory directory;
  const std::filesystem::path path = directory / "network.bin";
  Small a;
  Small b;
  learn(a, NetworkRecipe{6, 12, 3, 1});
  learn(b, NetworkRecipe{5, 10, 4, 2});
  const std::vector<std::uint8_t> bytes_a = encode_to_bytes(a);
  const std::vector<std::uint8_t> bytes_b = encode_to_bytes(b);
  REQUIRE(save_network(path, a).ok());

  int loaded_a = 0;
  int loaded_b = 0;
  for (int kill = 0; kill < kKills; ++kill) {
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) save_alternately_forever(path, a, b);

    // A prime step spreads the kill times over the whole range instead of repeating a few.
    std::this_thread::sleep_for(kMinSavingTime + std::chrono::microseconds(kill * 7919) % kSavingTimeSpread);
    REQUIRE(::kill(child, SIGKILL) == 0);
    int wait_status = 0;
    REQUIRE(::waitpid(child, &wait_status, 0) == child);
    INFO("kill " << kill);
    REQUIRE(WIFSIGNALED(wait_status));
    REQUIRE(WTERMSIG(wait_status) == SIGKILL);

    Small loaded;
    const FileStatus status = load_network(path, loaded);
    REQUIRE(status.message.empty());
    const std::vector<std::uint8_t> bytes = encode_to_bytes(loaded);
    REQUIRE((bytes == bytes_a || bytes == bytes_b));
    (bytes == bytes_a ? loaded_a : loaded_b) += 1;
  }
  WARN("loaded network a " << loaded_a << " times, b " << loaded_b << " times; "
                           << directory.entries_except("network.bin").size() << " temporaries left by kills");

  Small c;
  learn(c, NetworkRecipe{7, 14, 2, 3});
  REQUIRE(save_network(path, c).ok());
  Small loaded;
  REQUIRE(load_network(path, loaded).ok());
  require_same_network(c, loaded);
}
