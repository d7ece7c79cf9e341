#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "host/telemetry/telemetry_bridge.hpp"

using namespace leash::telemetry;

namespace {

BridgeParameters parameters(std::uint32_t domain_id) {
  BridgeParameters result;
  result.program = LEASH_TELEMETRY_BRIDGE;
  result.participant.domain_id = domain_id;
  result.participant.config_file = LEASH_DDS_LOOPBACK_CONFIG;
  return result;
}

bool process_exists(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

}  // namespace

TEST_CASE("The DDS process starts, is started again when it dies, and stops with the bridge") {
  pid_t first = 0;
  {
    TelemetryBridge bridge(parameters(126));
    first = bridge.status().pid;
    REQUIRE(first > 0);
    CHECK(bridge.status().starts == 1);
    REQUIRE(::kill(first, SIGKILL) == 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while ((bridge.status().pid == 0 || bridge.status().pid == first) && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const BridgeStatus status = bridge.status();
    CHECK(status.starts == 2);
    CHECK(status.exits == 1);
    CHECK(status.last_exit_signal == SIGKILL);
    REQUIRE(status.pid > 0);
    CHECK(status.pid != first);
    first = status.pid;
    // Pushing never waits for the process: a full ring refuses and counts.
    StreamSample sample;
    for (int i = 0; i < 1000; ++i) bridge.rings().push(sample);
    CHECK(bridge.rings().counts().streams_queued + bridge.rings().counts().streams_dropped == 1000);
  }
  CHECK_FALSE(process_exists(first));
}

TEST_CASE("A DDS process that stops beating is killed and started again, and its successor is left alone") {
  TelemetryBridge bridge(parameters(126));
  const pid_t stopped = bridge.status().pid;
  REQUIRE(::kill(stopped, SIGSTOP) == 0);
  const auto stop_time = std::chrono::steady_clock::now();
  const auto deadline = stop_time + std::chrono::seconds(5);
  while ((bridge.status().pid == 0 || bridge.status().pid == stopped) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const double replaced_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - stop_time).count();
  // hang_after_s (1 s) of a still heartbeat, then the restart delay (0.2 s).
  CHECK(replaced_s > 1.0);
  CHECK(replaced_s < 2.5);
  CHECK_FALSE(process_exists(stopped));
  // The next one beats: still the same process two hang periods later.
  const pid_t next = bridge.status().pid;
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  const BridgeStatus status = bridge.status();
  CHECK(status.pid == next);
  CHECK(status.starts == 2);
  CHECK(status.exits == 1);
  CHECK(status.hangs == 1);
  CHECK(status.last_exit_signal == SIGKILL);
  std::printf("telemetry bridge: a stopped DDS process replaced after %.3f s\n", replaced_s);
}

TEST_CASE("A DDS process that cannot start is an error naming it") {
  BridgeParameters missing = parameters(127);
  missing.program = "/nonexistent/leash_telemetry_bridge";
  CHECK_THROWS_WITH(TelemetryBridge(missing), Catch::Contains("/nonexistent/leash_telemetry_bridge"));

  const std::string bad_config = std::string(LEASH_TEST_OUT) + "/bad-cyclone.xml";
  std::ofstream(bad_config) << "<CycloneDDS><Domain><General><NoSuchSetting>1</NoSuchSetting>";
  BridgeParameters broken = parameters(127);
  broken.participant.config_file = bad_config;
  CHECK_THROWS_WITH(TelemetryBridge(broken), Catch::Contains("exited with code 1 before it was ready"));
}

TEST_CASE("Shared memory that is not this build's telemetry rings is refused") {
  const int wrong_size = ::memfd_create("not-leash", 0);
  REQUIRE(wrong_size >= 0);
  REQUIRE(::ftruncate(wrong_size, 4096) == 0);
  CHECK_THROWS_WITH(SharedTelemetryRings::attach(wrong_size), Catch::Contains("another build"));
  ::close(wrong_size);
  CHECK_THROWS_AS(SharedTelemetryRings::attach(12345), std::runtime_error);  // not a descriptor at all

  // The DDS process says so and exits 2 (the bridge would start it again, slower and slower).
  const pid_t child = ::fork();
  if (child == 0) {
    ::execl(LEASH_TELEMETRY_BRIDGE, LEASH_TELEMETRY_BRIDGE, "--shared-memory-fd", "0", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
}
