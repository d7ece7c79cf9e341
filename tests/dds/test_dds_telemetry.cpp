// The telemetry over real Cyclone DDS on loopback, the subscriber in another process (leash_telemetry echo).
// Each test has its own domain id; every wait is bounded.

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <thread>

#include "host/telemetry/telemetry_publisher.hpp"
#include "tests/dds/subscriber_output.hpp"

using namespace leash::telemetry;
using leash::test::ChildProcess;
using leash::test::read_subscriber;
using leash::test::read_until_ready;
using leash::test::SubscriberOutput;

namespace {

constexpr double kDiscoveryTimeout_s = 15.0;

PublisherParameters parameters(std::uint32_t domain_id) {
  PublisherParameters result;
  result.participant.domain_id = domain_id;
  result.participant.config_file = LEASH_DDS_LOOPBACK_CONFIG;
  result.stats_period_s = 0.2;
  return result;
}

std::vector<std::string> echo_command(std::uint32_t domain_id, const std::string& extra_timeout_s) {
  return {LEASH_TELEMETRY_TOOL, "echo", "--domain-id", std::to_string(domain_id), "--dds-config",
          LEASH_DDS_LOOPBACK_CONFIG, "--timeout", extra_timeout_s};
}

/// A distinct, checkable sample per step k.
StreamSample sample_for(int k) {
  StreamSample sample;
  sample.time_s = 10.0 + 0.05 * k;
  sample.model.place_cell_count = static_cast<std::uint32_t>(k % 5);
  for (int i = 0; i < k % 5; ++i) sample.model.place_cell_activities[static_cast<std::size_t>(i)] = 0.1F * static_cast<float>(i + 1);
  sample.model.raw_winner = k;
  sample.model.winner = k + 1;
  sample.model.theta_d_rad = 0.25F;
  sample.model.active_context = 3;
  sample.model.active_context_inhibits = static_cast<std::uint32_t>(k % 3);
  sample.model.vigilance = 0.5F;
  sample.model.interaction = k % 2 == 0;
  sample.counts.place_cells = static_cast<std::uint32_t>(k / 4);
  sample.range_m = 1.0F + 0.125F * static_cast<float>(k);
  sample.joystick_axes = {0.5F, 0.0F, 0.0F, -0.25F};
  sample.joystick_buttons = 0b11U;
  sample.command_forward_mps = 0.125F;
  sample.command_turn_radps = -0.5F;
  sample.has_true_pose = true;
  sample.true_x_m = static_cast<double>(k);
  sample.true_y_m = 2.0;
  sample.true_heading_rad = 0.75;
  return sample;
}

TelemetryEvent event(EventKind kind, int index) {
  TelemetryEvent result;
  result.kind = kind;
  result.time_s = 11.0 + index;
  result.index = index;
  result.active_context = 5;
  result.raw_winner = 2;
  result.winner = 1;
  result.heading_rad = 1.5F;
  result.gripper = 1;
  return result;
}

}  // namespace

TEST_CASE("A subscriber in another process receives every stream and event with its content") {
  constexpr std::uint32_t kDomain = 101;
  constexpr int kSamples = 20;
  std::vector<std::string> command = echo_command(kDomain, "60");
  command.push_back("--ready");
  command.push_back("--until-stdin-closes");
  ChildProcess subscriber(command);
  SubscriberOutput output;
  {
    TelemetryPublisher publisher(parameters(kDomain));
    REQUIRE(read_until_ready(subscriber, kDiscoveryTimeout_s, output));
    REQUIRE(publisher.wait_for_subscribers(kDiscoveryTimeout_s));

    REQUIRE(publisher.publish(event(EventKind::correction_started, 1)));
    REQUIRE(publisher.publish(event(EventKind::context_recruited, 4)));
    REQUIRE(publisher.publish(event(EventKind::place_cell_recruited, 7)));
    REQUIRE(publisher.publish(event(EventKind::correction_ended, 1)));
    for (int k = 0; k < kSamples; ++k) {
      // 20 Hz pacing is not needed on loopback; draining keeps the 8-slot ring from ever filling.
      REQUIRE(publisher.publish(sample_for(k)));
      REQUIRE(publisher.wait_until_drained(2.0));
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    CHECK(publisher.stats().streams_dropped == 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }  // the publisher writes its final stats
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  subscriber.close_stdin();
  read_subscriber(subscriber, 10.0, output);
  CHECK(subscriber.wait(10.0) == 0);

  const auto& models = output.of("rt/leash/model_state");
  REQUIRE(models.size() == kSamples);
  for (int k = 0; k < kSamples; ++k) {
    const auto& model = models[static_cast<std::size_t>(k)];
    INFO("sample " << k);
    CHECK(model["raw_winner"] == k);
    CHECK(model["winner"] == k + 1);
    CHECK(model["place_cell_count"] == k % 5);
    CHECK(model["place_cell_activities"].size() == static_cast<std::size_t>(k % 5));
    CHECK(model["interaction"] == (k % 2 == 0));
    CHECK(model["active_context_inhibits"] == k % 3);
    CHECK(model["header"]["frame_id"] == "leash");
    CHECK(model["header"]["stamp"]["sec"] == 10 + (k * 5) / 100);
  }
  CHECK(models[4]["place_cell_activities"][3].get<double>() == Approx(0.4));
  CHECK(models[0]["theta_d"].get<double>() == 0.25);

  const auto& ranges = output.of("rt/leash/ultrasonic");
  REQUIRE(ranges.size() == kSamples);
  CHECK(ranges[8]["range"].get<double>() == 2.0);
  CHECK(ranges[8]["radiation_type"] == 0);
  const auto& joys = output.of("rt/leash/joy");
  REQUIRE(joys.size() == kSamples);
  CHECK(joys[0]["axes"] == nlohmann::json({0.5, 0.0, 0.0, -0.25}));
  CHECK(joys[0]["buttons"] == nlohmann::json({1, 1, 0, 0, 0, 0, 0, 0}));
  const auto& commands = output.of("rt/leash/cmd_vel");
  REQUIRE(commands.size() == kSamples);
  CHECK(commands[3]["linear"]["x"].get<double>() == 0.125);
  CHECK(commands[3]["angular"]["z"].get<double>() == -0.5);
  const auto& poses = output.of("rt/leash/true_pose");
  REQUIRE(poses.size() == kSamples);
  CHECK(poses[13]["x"].get<double>() == 13.0);
  CHECK(poses[13]["theta"].get<double>() == 0.75);

  // Counts are sent when they change: place_cells = k / 4 takes 5 values.
  const auto& counts = output.of("rt/leash/learning_counts");
  REQUIRE(counts.size() == 5);
  CHECK(counts.back()["place_cells"] == 4);

  const auto& phases = output.of("rt/leash/correction_phase");
  REQUIRE(phases.size() == 2);
  CHECK(phases[0]["started"] == true);
  CHECK(phases[1]["started"] == false);
  CHECK(phases[1]["phase"] == 1);
  const auto& contexts = output.of("rt/leash/context_recruited");
  REQUIRE(contexts.size() == 1);
  CHECK(contexts[0]["context"] == 4);
  CHECK(contexts[0]["raw_winner"] == 2);
  CHECK(contexts[0]["gripper"] == 1);
  const auto& cells = output.of("rt/leash/place_cell_recruited");
  REQUIRE(cells.size() == 1);
  CHECK(cells[0]["place_cell"] == 7);
  CHECK(cells[0]["heading"].get<double>() == 1.5);
  CHECK(cells[0]["active_context"] == 5);

  const auto& stats = output.of("rt/leash/telemetry_stats");
  REQUIRE_FALSE(stats.empty());
  CHECK(stats.back()["streams_queued"] == kSamples);
  CHECK(stats.back()["events_queued"] == 4);
  CHECK(stats.back()["streams_dropped"] == 0);
  CHECK(stats.back()["write_errors"] == 0);
}

TEST_CASE("A late subscriber gets the events, counts and stats but no old stream sample") {
  constexpr std::uint32_t kDomain = 102;
  TelemetryPublisher publisher(parameters(kDomain));
  REQUIRE(publisher.publish(event(EventKind::place_cell_recruited, 0)));
  REQUIRE(publisher.publish(event(EventKind::place_cell_recruited, 1)));
  REQUIRE(publisher.publish(event(EventKind::context_recruited, 0)));
  StreamSample first = sample_for(0);
  first.counts.contexts = 1;
  REQUIRE(publisher.publish(first));
  REQUIRE(publisher.wait_until_drained(2.0));
  StreamSample second = sample_for(1);
  second.counts.place_cells = 2;
  second.counts.contexts = 1;
  REQUIRE(publisher.publish(second));
  REQUIRE(publisher.wait_until_drained(2.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // stats written at least once

  // Started only now: everything above was written before it existed. 4 s covers discovery on loopback.
  ChildProcess subscriber(echo_command(kDomain, "4"));
  const SubscriberOutput output = read_subscriber(subscriber, 10.0);
  CHECK(subscriber.wait(10.0) == 0);

  CHECK(output.of("rt/leash/model_state").empty());  // best-effort volatile: gone
  const auto& cells = output.of("rt/leash/place_cell_recruited");
  REQUIRE(cells.size() == 2);
  CHECK(cells[0]["place_cell"] == 0);
  CHECK(cells[1]["place_cell"] == 1);
  CHECK(output.of("rt/leash/context_recruited").size() == 1);
  const auto& counts = output.of("rt/leash/learning_counts");
  REQUIRE(counts.size() == 1);  // keep-last 1: the latest only
  CHECK(counts[0]["place_cells"] == 2);
  CHECK(counts[0]["contexts"] == 1);
  const auto& stats = output.of("rt/leash/telemetry_stats");
  REQUIRE(stats.size() >= 1);
  CHECK(stats[0]["streams_queued"] == 2);
  CHECK(stats[0]["events_queued"] == 3);
}

TEST_CASE("A full queue counts drops and never blocks the control thread") {
  constexpr std::uint32_t kDomain = 103;
  TelemetryPublisher publisher(parameters(kDomain));
  constexpr int kPushes = 5000;
  const StreamSample sample = sample_for(3);
  int refused = 0;
  for (int i = 0; i < kPushes; ++i) {
    if (!publisher.publish(sample)) ++refused;
  }
  int refused_events = 0;
  for (int i = 0; i < 20 * kPushes; ++i) {
    if (!publisher.publish(event(EventKind::context_recruited, i))) ++refused_events;
  }
  const PublisherStats stats = publisher.stats();
  // Five DDS writes per sample take far longer than a copy into the ring: the 8 slots fill.
  CHECK(refused > 0);
  CHECK(stats.streams_dropped == static_cast<std::uint64_t>(refused));
  CHECK(stats.streams_queued + stats.streams_dropped == kPushes);
  CHECK(refused_events > 0);
  CHECK(stats.events_dropped == static_cast<std::uint64_t>(refused_events));
  CHECK(stats.events_queued + stats.events_dropped == 20 * kPushes);
  CHECK(publisher.wait_until_drained(10.0));
  CHECK(publisher.stats().write_errors == 0);
}

TEST_CASE("A missing config file or a bad domain id is a clear error") {
  PublisherParameters missing = parameters(104);
  missing.participant.config_file = "/nonexistent/cyclone.xml";
  CHECK_THROWS_WITH(TelemetryPublisher(missing), Catch::Contains("/nonexistent/cyclone.xml"));
  PublisherParameters bad_domain = parameters(300);
  CHECK_THROWS_WITH(TelemetryPublisher(bad_domain), Catch::Contains("out of range"));
}

TEST_CASE("leash_telemetry record --format jsonl writes the samples it receives to a file, a JSON line each") {
  constexpr std::uint32_t kDomain = 106;
  const std::string path = std::string(LEASH_TEST_OUT) + "/recording.jsonl";
  std::remove(path.c_str());
  TelemetryPublisher publisher(parameters(kDomain));
  REQUIRE(publisher.publish(event(EventKind::place_cell_recruited, 3)));
  REQUIRE(publisher.publish(event(EventKind::correction_started, 1)));
  REQUIRE(publisher.wait_until_drained(2.0));

  ChildProcess recorder({LEASH_TELEMETRY_TOOL, "record", "--format", "jsonl", "--out", path, "--domain-id",
                         std::to_string(kDomain), "--dds-config", LEASH_DDS_LOOPBACK_CONFIG, "--timeout", "3", "--topics",
                         "rt/leash/place_cell_recruited,rt/leash/correction_phase"});
  REQUIRE(recorder.wait(15.0) == 0);

  std::ifstream recording(path);
  REQUIRE(recording);
  std::vector<nlohmann::json> lines;
  std::string line;
  while (std::getline(recording, line)) lines.push_back(nlohmann::json::parse(line));
  REQUIRE(lines.size() == 2);
  std::set<std::string> topics_seen;
  for (const auto& message : lines) topics_seen.insert(message["topic"].get<std::string>());
  CHECK(topics_seen == std::set<std::string>{"rt/leash/place_cell_recruited", "rt/leash/correction_phase"});
  for (const auto& message : lines) {
    if (message["topic"] == "rt/leash/place_cell_recruited") {
      CHECK(message["type"] == "leash_msgs::msg::dds_::PlaceCellRecruited_");
      CHECK(message["data"]["place_cell"] == 3);
    }
  }
}

TEST_CASE("leash_telemetry refuses a topic it does not know") {
  ChildProcess echo({LEASH_TELEMETRY_TOOL, "echo", "--domain-id", "107", "--dds-config", LEASH_DDS_LOOPBACK_CONFIG,
                     "--timeout", "1", "--topics", "rt/leash/nonsense"});
  CHECK(echo.wait(10.0) == 2);
}
