#include "host/telemetry/telemetry_bridge.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "host/telemetry/dds_security.hpp"

extern char** environ;

namespace leash::telemetry {

namespace {

using Clock = std::chrono::steady_clock;

Clock::duration seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

/// A child that lived less than this before it ended did not really start: the next start waits longer.
constexpr double kQuickExitS = 2.0;
constexpr double kLongestRestartDelayS = 5.0;

/// What the constructor refuses before it starts anything.
void check(const BridgeParameters& parameters) {
  const RemoteTeachingLink& remote = parameters.remote_teaching;
  if (!parameters.telemetry && remote.credentials_dir.empty()) {
    throw std::runtime_error("the DDS process has nothing to do: neither telemetry nor remote teaching");
  }
  if (remote.credentials_dir.empty()) return;
  if (parameters.telemetry && remote.domain_id == parameters.participant.domain_id) {
    throw std::runtime_error("remote teaching and telemetry need two DDS domains, both are " +
                             std::to_string(remote.domain_id) + " (Cyclone opens a domain once per process)");
  }
  require_readable(credentials_in(remote.credentials_dir, "robot"));
}

std::string exit_description(int status) {
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + ::strsignal(WTERMSIG(status));
  return "exited with code " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

std::string bridge_program_beside() {
  std::vector<char> path(4096);
  const ssize_t length = ::readlink("/proc/self/exe", path.data(), path.size() - 1);
  if (length <= 0) return "leash_telemetry_bridge";
  std::string self(path.data(), static_cast<std::size_t>(length));
  return self.substr(0, self.rfind('/') + 1) + "leash_telemetry_bridge";
}

TelemetryBridge::TelemetryBridge(const BridgeParameters& parameters)
    : parameters_((check(parameters), parameters)), shared_(SharedTelemetryRings::create()) {
  const pid_t pid = spawn(parameters_.wait_for_subscribers_s);
  const auto deadline = Clock::now() + seconds(parameters_.start_timeout_s + parameters_.wait_for_subscribers_s);
  while (shared_.writer_starts() == 0) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      throw std::runtime_error("the telemetry process " + parameters_.program + " " + exit_description(status) +
                               " before it was ready");
    }
    if (Clock::now() >= deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
      throw std::runtime_error("the telemetry process " + parameters_.program + " was not ready within " +
                               std::to_string(parameters_.start_timeout_s) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  supervisor_ = std::thread([this] { supervise(); });
}

TelemetryBridge::~TelemetryBridge() {
  stop_ = true;
  supervisor_.join();
  const pid_t pid = status().pid;
  if (pid == 0) return;
  ::kill(pid, SIGTERM);
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (!reap(pid)) {
    if (Clock::now() >= deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

BridgeStatus TelemetryBridge::status() const {
  const std::lock_guard lock(status_mutex_);
  return status_;
}

pid_t TelemetryBridge::spawn(double wait_for_subscribers_s) {
  // The rings' descriptor is close-on-exec; dup2 onto a number of its own gives the child a copy without the flag.
  const int child_fd = shared_.fd() == 3 ? 4 : 3;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, shared_.fd(), child_fd);
  std::vector<std::string> arguments{parameters_.program, "--shared-memory-fd", std::to_string(child_fd)};
  if (parameters_.telemetry) {
    arguments.insert(arguments.end(), {"--domain-id", std::to_string(parameters_.participant.domain_id)});
    if (!parameters_.participant.config_file.empty()) {
      arguments.insert(arguments.end(), {"--dds-config", parameters_.participant.config_file});
    }
    if (wait_for_subscribers_s > 0.0) {
      arguments.insert(arguments.end(), {"--wait-for-subscribers", std::to_string(wait_for_subscribers_s)});
    }
  } else {
    arguments.emplace_back("--no-telemetry");
  }
  const RemoteTeachingLink& remote = parameters_.remote_teaching;
  if (!remote.credentials_dir.empty()) {
    arguments.insert(arguments.end(), {"--remote-joy-credentials", remote.credentials_dir, "--remote-joy-domain-id",
                                       std::to_string(remote.domain_id)});
    if (!remote.config_file.empty()) arguments.insert(arguments.end(), {"--remote-joy-dds-config", remote.config_file});
  }
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int failed = ::posix_spawn(&pid, parameters_.program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (failed != 0) {
    throw std::runtime_error("cannot start the telemetry process " + parameters_.program + ": " + std::strerror(failed));
  }
  const std::lock_guard lock(status_mutex_);
  ++status_.starts;
  status_.pid = pid;
  return pid;
}

bool TelemetryBridge::reap(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, WNOHANG) != pid) return false;
  // It cannot say so itself: remote teaching has no reader until the next child has one.
  shared_.remote_joy().reader_up.store(false);
  const std::lock_guard lock(status_mutex_);
  ++status_.exits;
  status_.last_exit_signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  status_.last_exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 0;
  status_.pid = 0;
  return true;
}

void TelemetryBridge::kill_hung(pid_t pid) {
  shared_.remote_joy().reader_up.store(false);
  ::kill(pid, SIGKILL);  // a stopped process dies of it too; reap() sees it next
  const std::lock_guard lock(status_mutex_);
  ++status_.hangs;
}

void TelemetryBridge::supervise() {
  pid_t pid = status().pid;
  auto started = Clock::now();
  auto restart_at = Clock::now();
  double delay_s = parameters_.restart_delay_s;
  std::uint64_t ready_starts = shared_.writer_starts();  // the first child is ready: the constructor waited
  std::uint64_t last_heartbeats = shared_.heartbeats();
  auto last_beat = Clock::now();
  bool killed = false;  // the running child was killed for hanging
  while (!stop_) {
    const auto now = Clock::now();
    if (pid != 0 && reap(pid)) {
      const bool quick = now - started < seconds(kQuickExitS);
      delay_s = quick ? std::min(2.0 * delay_s, kLongestRestartDelayS) : parameters_.restart_delay_s;
      restart_at = now + seconds(delay_s);
      pid = 0;
    } else if (pid != 0) {
      const bool ready = shared_.writer_starts() == ready_starts;
      const std::uint64_t heartbeats = shared_.heartbeats();
      if (!ready || heartbeats != last_heartbeats) last_beat = now;
      last_heartbeats = heartbeats;
      const bool not_ready_in_time = !ready && now - started > seconds(parameters_.start_timeout_s);
      if (!killed && (not_ready_in_time || (ready && now - last_beat > seconds(parameters_.hang_after_s)))) {
        kill_hung(pid);
        killed = true;  // once: it may take a moment to die, and is reaped then
      }
    }
    if (pid == 0 && now >= restart_at) {
      try {
        ready_starts = shared_.writer_starts() + 1;
        pid = spawn(0.0);  // a restart does not wait for subscribers: the control loop is already running
        started = Clock::now();
        last_beat = started;  // it may be ready before the next look: its heartbeat is judged from now
        killed = false;
      } catch (const std::runtime_error&) {
        restart_at = now + seconds(kLongestRestartDelayS);  // the program went away: try again later
      }
    }
    std::this_thread::sleep_for(seconds(parameters_.monitor_period_s));
  }
}

}  // namespace leash::telemetry
