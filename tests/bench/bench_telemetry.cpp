// Benchmark (prints numbers; asserts nothing about time): the telemetry over Cyclone DDS on loopback, with the
// subscriber in another process (this program, started again with --subscriber).
//   1. 20 Hz with the full state (256 place cells): drops, and end-to-end latency (publish() on the control
//      thread to the subscriber's take, on the shared monotonic clock);
//   2. the cost of publish() on the control thread (goal < 5 us), one sample at a time;
//   3. samples per second: publish() as fast as possible for a second.
//
//
// --writer process (the default, as leash_runtime and leash_sil run): the control thread pushes into the shared
// rings and leash_telemetry_bridge, a process of its own, writes DDS (host/telemetry/telemetry_bridge.hpp);
// --writer thread: the in-process publisher thread of TelemetryPublisher, as before the DDS process existed.
//
//   bench_telemetry --dds-config FILE [--domain-id N] [--seconds-at-20hz S] [--writer process|thread]

#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "host/telemetry/message_mapping.hpp"
#include "host/telemetry/telemetry_bridge.hpp"
#include "host/telemetry/telemetry_publisher.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/percentiles.hpp"

namespace {

using namespace leash::telemetry;
using Clock = std::chrono::steady_clock;

double now_s() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

/// Subscriber mode: a line "index latency_us" per model_state sample, until stdin closes (or 120 s).
int subscribe(const ParticipantParameters& dds) {
  const Participant participant(dds);
  const TopicInfo& info = topic_info(Topic::model_state);
  const dds_entity_t topic = create_topic(participant.handle(), info);
  dds_qos_t* qos = create_recorder_qos(info.qos);
  const dds_entity_t reader = dds_create_reader(participant.handle(), topic, qos, nullptr);
  dds_delete_qos(qos);
  if (reader < 0) return 2;
  const dds_entity_t waitset = dds_create_waitset(participant.handle());
  dds_waitset_attach(waitset, dds_create_readcondition(reader, DDS_ANY_STATE), 0);
  bool ready = false;
  const auto deadline = Clock::now() + std::chrono::seconds(120);
  while (Clock::now() < deadline) {
    dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(10));
    void* samples[64] = {};
    dds_sample_info_t infos[64];
    const dds_return_t count = dds_take(reader, samples, infos, 64, 64);
    const double received_s = now_s();
    for (dds_return_t i = 0; i < count; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* model = static_cast<const leash_msgs_msg_dds__ModelState_*>(samples[i]);
      std::printf("%d %.3f\n", model->raw_winner, (received_s - from_time(model->header.stamp)) * 1e6);
    }
    if (count > 0) dds_return_loan(reader, samples, count);
    if (!ready) {
      dds_subscription_matched_status_t status{};
      dds_get_subscription_matched_status(reader, &status);
      if (status.current_count > 0) {
        std::printf("ready\n");
        std::fflush(stdout);
        ready = true;
      }
    }
    pollfd descriptor{STDIN_FILENO, POLLIN, 0};
    if (::poll(&descriptor, 1, 0) > 0) break;  // stdin closed (or written to): done
  }
  std::fflush(stdout);
  return 0;
}

StreamSample full_sample(int index) {
  StreamSample sample;
  sample.model.place_cell_count = kMaxPlaceCells;
  for (std::size_t i = 0; i < kMaxPlaceCells; ++i) sample.model.place_cell_activities[i] = 0.001F * static_cast<float>(i);
  sample.model.raw_winner = index;
  sample.has_true_pose = true;
  return sample;
}

void report(const char* what, std::vector<double>& samples_us) {
  if (samples_us.empty()) {
    std::printf("%-44s no samples\n", what);
    return;
  }
  const leash::test::Percentiles s = leash::test::percentiles(samples_us);
  std::printf("%-44s n=%6zu  median %9.2f us  p99 %9.2f us  max %9.2f us\n", what, samples_us.size(), s.median, s.p99,
              s.max);
}

/// The writer under test, behind what the control thread needs of it.
class Writer {
 public:
  Writer(const std::string& kind, const ParticipantParameters& dds) {
    if (kind == "thread") {
      PublisherParameters parameters;
      parameters.participant = dds;
      publisher_ = std::make_unique<TelemetryPublisher>(parameters);
      rings_ = &publisher_->rings();
    } else {
      BridgeParameters parameters;
      parameters.program = LEASH_TELEMETRY_BRIDGE;
      parameters.participant = dds;
      bridge_ = std::make_unique<TelemetryBridge>(parameters);
      rings_ = &bridge_->rings();
    }
  }
  TelemetryRings& rings() { return *rings_; }
  /// Until the rings are empty (taken by the writer, which writes each at once), or timeout_s.
  void wait_until_taken(double timeout_s) const {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (!rings_->empty() && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::microseconds(100));
  }

 private:
  std::unique_ptr<TelemetryPublisher> publisher_;
  std::unique_ptr<TelemetryBridge> bridge_;
  TelemetryRings* rings_ = nullptr;
};

}  // namespace

int main(int argc, char** argv) {
  ParticipantParameters dds;
  dds.domain_id = 125;
  bool subscriber = false;
  double seconds_at_20hz = 5.0;
  CLI::App app{"the telemetry publisher's cost on the control thread and its latency to a subscriber"};
  app.add_option("--dds-config", dds.config_file, "Cyclone DDS config file")->required()->check(CLI::ExistingFile);
  app.add_option("--domain-id", dds.domain_id, "DDS domain id")->check(CLI::Range(0, 230));
  app.add_option("--seconds-at-20hz", seconds_at_20hz, "length of the 20 Hz part, s")->check(CLI::Range(0.1, 3600.0));
  app.add_flag("--subscriber", subscriber, "be the subscriber process (the bench starts it)");
  std::string writer_kind = "process";
  app.add_option("--writer", writer_kind, "who writes DDS: process (leash_telemetry_bridge) or thread (in process)")
      ->check(CLI::IsMember({"process", "thread"}));
  CLI11_PARSE(app, argc, argv);
  if (subscriber) return subscribe(dds);

  leash::test::ChildProcess child({argv[0], "--subscriber", "--dds-config", dds.config_file, "--domain-id",
                                   std::to_string(dds.domain_id)});
  Writer writer(writer_kind, dds);
  TelemetryRings& rings = writer.rings();
  std::string line;
  if (!child.read_line(line, 15.0) || line != "ready") {
    std::fprintf(stderr, "bench_telemetry: the subscriber did not match within 15 s\n");
    return 1;
  }
  // The reader has matched the writer; give the writer's side of discovery a moment too.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));

  // 1. 20 Hz, full state.
  const int at_20hz = static_cast<int>(seconds_at_20hz * 20.0);
  std::vector<double> cost_20hz_us;
  auto next = Clock::now();
  for (int k = 0; k < at_20hz; ++k) {
    StreamSample sample = full_sample(k);
    const auto start = Clock::now();
    sample.time_s = now_s();
    rings.push(sample);
    cost_20hz_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    next += std::chrono::milliseconds(50);
    std::this_thread::sleep_until(next);
  }
  const PublisherStats after_20hz = rings.counts();

  // 2. publish() one sample at a time, the ring drained in between.
  constexpr int kCostSamples = 2000;
  std::vector<double> cost_us;
  for (int k = 0; k < kCostSamples; ++k) {
    StreamSample sample = full_sample(100000 + k);
    const auto start = Clock::now();
    sample.time_s = now_s();
    rings.push(sample);
    cost_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    writer.wait_until_taken(1.0);
  }

  // 3. As fast as possible for one second.
  const PublisherStats before_burst = rings.counts();
  const auto burst_start = Clock::now();
  int burst_index = 200000;
  while (Clock::now() - burst_start < std::chrono::seconds(1)) {
    StreamSample sample = full_sample(burst_index++);
    sample.time_s = now_s();
    rings.push(sample);
  }
  writer.wait_until_taken(5.0);
  const double burst_s = std::chrono::duration<double>(Clock::now() - burst_start).count();
  const PublisherStats after_burst = rings.counts();

  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  child.close_stdin();
  std::vector<double> latency_20hz_us;
  std::vector<double> latency_one_us;
  int received_20hz = 0;
  int received_burst = 0;
  while (child.read_line(line, 10.0)) {
    int index = 0;
    double latency_us = 0.0;
    if (std::sscanf(line.c_str(), "%d %lf", &index, &latency_us) != 2) continue;
    if (index < 100000) {
      ++received_20hz;
      latency_20hz_us.push_back(latency_us);
    } else if (index < 200000) {
      latency_one_us.push_back(latency_us);
    } else {
      ++received_burst;
    }
  }
  child.wait(10.0);

  const std::uint64_t burst_written = after_burst.streams_queued - before_burst.streams_queued;
  std::printf("telemetry over Cyclone DDS on loopback, full state (%zu place cells), subscriber in another process, "
              "DDS written by %s\n", kMaxPlaceCells,
              writer_kind == "process" ? "leash_telemetry_bridge (a process of its own)" : "a thread of this process");
  std::printf("20 Hz for %.1f s: %d published, %llu dropped, %d received\n", seconds_at_20hz, at_20hz,
              static_cast<unsigned long long>(after_20hz.streams_dropped), received_20hz);
  report("push on the control thread, 20 Hz", cost_20hz_us);
  report("push on the control thread, one at a time", cost_us);
  std::printf("%-44s goal 5 us\n", "");
  report("end-to-end latency at 20 Hz", latency_20hz_us);
  report("end-to-end latency, one sample at a time", latency_one_us);
  std::printf("flat out for %.2f s: %.0f samples/s written (%llu), %.0f samples/s dropped at the ring, %.0f/s received\n",
              burst_s, static_cast<double>(burst_written) / burst_s, static_cast<unsigned long long>(burst_written),
              static_cast<double>(after_burst.streams_dropped - before_burst.streams_dropped) / burst_s,
              received_burst / burst_s);
  std::printf("(each sample is 5 DDS messages: model_state, ultrasonic, joy, cmd_vel, true_pose)\n");
  return 0;
}
