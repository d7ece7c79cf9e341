// leash_sil --telemetry publishes the simulated run: one circuit round, read by leash_telemetry echo.

#include <catch2/catch.hpp>

#include <chrono>
#include <string>
#include <thread>

#include "tests/dds/subscriber_output.hpp"

using leash::test::ChildProcess;
using leash::test::read_subscriber;

TEST_CASE("leash_sil with telemetry publishes the state, the sensors, the pose and every learning event") {
  const std::string domain = "105";
  ChildProcess subscriber({LEASH_TELEMETRY_TOOL, "echo", "--domain-id", domain, "--dds-config",
                           LEASH_DDS_LOOPBACK_CONFIG, "--timeout", "120", "--until-stdin-closes"});
  // The subscriber's readers exist before the run starts; transient-local events cover a slow discovery.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ChildProcess sil({LEASH_SIL, "--scenario", "circuit", "--world", LEASH_WORLD, "--max-rounds", "1", "--reproduce",
                    "0", "--out", LEASH_SIL_OUT, "--telemetry", "--domain-id", domain, "--dds-config",
                    LEASH_DDS_LOOPBACK_CONFIG});
  std::string line;
  std::string stats_line;
  while (sil.read_line(line, 120.0)) {
    if (line.rfind("telemetry:", 0) == 0) stats_line = line;
  }
  REQUIRE(sil.wait(10.0) == 1);  // one round does not learn the circuit: exit code 1, not a failure to run
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  subscriber.close_stdin();
  const leash::test::SubscriberOutput output = read_subscriber(subscriber, 10.0);
  CHECK(subscriber.wait(10.0) == 0);
  INFO(stats_line);

  const auto& stats = output.of("rt/leash/telemetry_stats");
  REQUIRE_FALSE(stats.empty());
  const auto& final_stats = stats.back();
  CHECK(final_stats["events_dropped"] == 0);
  CHECK(final_stats["write_errors"] == 0);
  // A round is about 800 control steps of 50 ms: every one was queued or counted as a drop.
  const auto steps = final_stats["streams_queued"].get<std::uint64_t>() + final_stats["streams_dropped"].get<std::uint64_t>();
  CHECK(steps > 400);
  const auto& models = output.of("rt/leash/model_state");
  REQUIRE_FALSE(models.empty());
  CHECK(models.size() <= final_stats["streams_queued"].get<std::size_t>());
  CHECK(models.back()["place_cell_count"].get<int>() > 0);
  CHECK(models.back()["place_cell_activities"].size() == models.back()["place_cell_count"].get<std::size_t>());
  CHECK_FALSE(output.of("rt/leash/true_pose").empty());
  CHECK_FALSE(output.of("rt/leash/ultrasonic").empty());
  CHECK_FALSE(output.of("rt/leash/joy").empty());
  CHECK_FALSE(output.of("rt/leash/cmd_vel").empty());

  // Reliable: every recruitment the counts report arrived as an event, in order.
  const auto& counts = output.of("rt/leash/learning_counts");
  REQUIRE_FALSE(counts.empty());
  const auto place_cells = counts.back()["place_cells"].get<std::size_t>();
  CHECK(place_cells > 0);
  const auto& recruited = output.of("rt/leash/place_cell_recruited");
  REQUIRE(recruited.size() == place_cells);
  for (std::size_t i = 0; i < recruited.size(); ++i) CHECK(recruited[i]["place_cell"] == i);
  CHECK(output.of("rt/leash/context_recruited").size() == counts.back()["contexts"].get<std::size_t>());
  const auto& phases = output.of("rt/leash/correction_phase");
  REQUIRE_FALSE(phases.empty());
  CHECK(phases.front()["started"] == true);
  CHECK(phases.front()["phase"] == 1);
}
