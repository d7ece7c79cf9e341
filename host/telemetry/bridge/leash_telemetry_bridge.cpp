// leash_telemetry_bridge: the DDS writer of the robot's telemetry, in a process of its own (docs/telemetry.md,
// "DDS in a process of its own"). The control process (TelemetryBridge, host/telemetry/telemetry_bridge.hpp)
// starts it with the shared rings on a descriptor, and starts it again when it dies; it drains the rings into DDS
// until it gets SIGTERM or its parent goes away. Whatever Cyclone does in here, a crash included, ends this process
// only.
//
//   leash_telemetry_bridge --rings-fd N [--domain-id D] [--dds-config FILE] [--wait-for-subscribers S]
//
// --wait-for-subscribers: before it says it is ready, wait up to S seconds for a subscriber on every topic
// (TelemetryPublisher::wait_for_subscribers), and say whether they came.
//
// Exit code: 0 stopped; 1 DDS could not be set up; 2 bad arguments or not leash's rings on the descriptor.

#include <CLI/CLI.hpp>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <optional>
#include <thread>

#include "host/telemetry/shared_telemetry_rings.hpp"
#include "host/telemetry/telemetry_publisher.hpp"

namespace {

volatile std::sig_atomic_t stop_requested = 0;
void on_stop(int) { stop_requested = 1; }

}  // namespace

int main(int argc, char** argv) {
  int rings_fd = -1;
  double wait_for_subscribers_s = 0.0;
  leash::telemetry::PublisherParameters parameters;
  CLI::App app{"leash's telemetry DDS writer, started by the control process"};
  app.add_option("--rings-fd", rings_fd, "descriptor of the shared telemetry rings")->required()->check(CLI::NonNegativeNumber);
  app.add_option("--domain-id", parameters.participant.domain_id, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--dds-config", parameters.participant.config_file, "Cyclone DDS config file")->check(CLI::ExistingFile);
  app.add_option("--wait-for-subscribers", wait_for_subscribers_s, "seconds to wait for a subscriber on every topic")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  // Our parent is the control process: when it goes, so do we (and if it went before this line, we go now).
  const pid_t parent = ::getppid();
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) return 0;
  std::signal(SIGTERM, on_stop);
  std::signal(SIGINT, on_stop);

  std::optional<leash::telemetry::SharedTelemetryRings> shared;
  try {
    shared.emplace(leash::telemetry::SharedTelemetryRings::attach(rings_fd));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "leash_telemetry_bridge: %s\n", error.what());
    return 2;
  }
  leash::telemetry::TelemetryRings& rings = shared->rings();
  parameters.remote_teaching_counters = [&rings] { return rings.remote_counters(); };
  try {
    // The destructor writes what is still queued and the final stats.
    leash::telemetry::TelemetryPublisher publisher(parameters, rings);
    shared->mark_writer_ready(wait_for_subscribers_s > 0.0 && publisher.wait_for_subscribers(wait_for_subscribers_s));
    while (stop_requested == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "leash_telemetry_bridge: %s\n", error.what());
    return 1;
  }
  return 0;
}
