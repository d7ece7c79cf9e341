// leash_telemetry_bridge: the robot's DDS, in a process of its own (docs/telemetry.md, "DDS in a process of its
// own"): the writer of its telemetry and the reader of remote teaching's joystick. The control process
// (TelemetryBridge, host/telemetry/telemetry_bridge.hpp) starts it with their shared memory on a descriptor, and
// starts it again when it dies or hangs; it drains the rings into DDS and stores remote teaching's commands into
// the channel until it gets SIGTERM or its parent goes away. Whatever Cyclone does in here, a crash included, ends
// this process only.
//
//   leash_telemetry_bridge --shared-memory-fd N [--no-telemetry] [--domain-id D] [--dds-config FILE]
//                          [--wait-for-subscribers S]
//                          [--remote-joy-credentials DIR [--remote-joy-domain-id D] [--remote-joy-dds-config FILE]]
//
// --wait-for-subscribers: before it says it is ready, wait up to S seconds for a subscriber on every topic
// (TelemetryPublisher::wait_for_subscribers), and say whether they came. --remote-joy-credentials: read remote
// teaching, with the robot's credentials in DIR, on its own domain.
//
// Every 20 ms it beats its heartbeat in the shared memory if the publisher thread went round since the last beat
// (or, without telemetry, each time): a process stopped or stuck in DDS stops beating.
//
// Exit code: 0 stopped; 1 DDS could not be set up; 2 bad arguments or not leash's memory on the descriptor.

#include <CLI/CLI.hpp>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <thread>

#include "host/telemetry/dds_security.hpp"
#include "host/telemetry/remote_joy_reader.hpp"
#include "host/telemetry/shared_telemetry_rings.hpp"
#include "host/telemetry/telemetry_publisher.hpp"

namespace {

volatile std::sig_atomic_t stop_requested = 0;
void on_stop(int) { stop_requested = 1; }

}  // namespace

int main(int argc, char** argv) {
  int shared_fd = -1;
  bool no_telemetry = false;
  double wait_for_subscribers_s = 0.0;
  leash::telemetry::PublisherParameters telemetry;
  std::string remote_joy_credentials;
  leash::telemetry::ParticipantParameters remote_joy;
  CLI::App app{"leash's DDS process: telemetry writer and remote teaching reader, started by the control process"};
  app.add_option("--shared-memory-fd", shared_fd, "descriptor of the memory shared with the control process")
      ->required()
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--no-telemetry", no_telemetry, "do not publish telemetry (remote teaching only)");
  app.add_option("--domain-id", telemetry.participant.domain_id, "telemetry's DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--dds-config", telemetry.participant.config_file, "telemetry's Cyclone DDS config file")
      ->check(CLI::ExistingFile);
  app.add_option("--wait-for-subscribers", wait_for_subscribers_s, "seconds to wait for a subscriber on every topic")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--remote-joy-credentials", remote_joy_credentials, "read remote teaching with the robot's credentials here")
      ->check(CLI::ExistingDirectory);
  app.add_option("--remote-joy-domain-id", remote_joy.domain_id, "remote teaching's DDS domain id")
      ->check(CLI::Range(0, 232));
  app.add_option("--remote-joy-dds-config", remote_joy.config_file, "remote teaching's Cyclone DDS config file")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);

  // Our parent is the control process: when it goes, so do we (and if it went before this line, we go now).
  const pid_t parent = ::getppid();
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) return 0;
  std::signal(SIGTERM, on_stop);
  std::signal(SIGINT, on_stop);

  std::optional<leash::telemetry::SharedTelemetryRings> shared;
  try {
    shared.emplace(leash::telemetry::SharedTelemetryRings::attach(shared_fd));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "leash_telemetry_bridge: %s\n", error.what());
    return 2;
  }
  leash::telemetry::RemoteJoyChannel& channel = shared->remote_joy();
  telemetry.remote_teaching_counters = [&channel] { return channel.counters(); };
  try {
    // Remote teaching first: telemetry_stats then count its commands from the start. The publisher's destructor
    // writes what is still queued and the final stats.
    std::optional<leash::telemetry::RemoteJoyReader> reader;
    if (!remote_joy_credentials.empty()) {
      remote_joy.security = leash::telemetry::credentials_in(remote_joy_credentials, "robot");
      reader.emplace(remote_joy, channel);
    }
    std::optional<leash::telemetry::TelemetryPublisher> publisher;
    if (!no_telemetry) publisher.emplace(telemetry, shared->rings());
    shared->mark_writer_ready(publisher && wait_for_subscribers_s > 0.0 &&
                              publisher->wait_for_subscribers(wait_for_subscribers_s));
    std::uint64_t last_passes = 0;
    while (stop_requested == 0) {
      const std::uint64_t passes = publisher ? publisher->passes() : last_passes + 1;
      if (passes != last_passes) shared->beat();
      last_passes = passes;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "leash_telemetry_bridge: %s\n", error.what());
    return 1;
  }
  return 0;
}
