// leash_runtime with `joystick.source: remote` (docs/runtime.md, "Remote teaching"), as a subprocess on in-memory
// devices, steered by remote_joy_sender over DDS Security on loopback: a sender without credentials gets nothing
// in, the credentialed teacher's commands are accepted (and out-of-range ones refused) by the runtime's
// RemoteJoystick and turn the robot (taught_steps), and the runtime's telemetry on its other domain carries the
// counts; the DDS process that reads remote teaching, killed while teaching, is a teacher lost until the next one
// delivers commands. Domain ids 151 (telemetry) and 152 (remote teaching), 153 (teaching); every wait is bounded.

#include <catch2/catch.hpp>

#include <signal.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/dds/remote_teaching_support.hpp"
#include "tests/dds/subscriber_output.hpp"
#include "tests/support/child_process.hpp"

using namespace leash::test;

namespace {

constexpr std::uint32_t kTelemetryDomain = 151;
constexpr std::uint32_t kTeachingDomain = 152;

/// Telemetry on kTelemetryDomain, remote teaching on `teaching_domain`; `teaching`: a teaching session, whose
/// supervisor transitions are logged (log level debug).
std::string write_config(const std::filesystem::path& directory, const std::string& credentials,
                         std::uint32_t teaching_domain = kTeachingDomain, bool teaching = false) {
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  const std::filesystem::path path = directory / "robot.yaml";
  std::ofstream out(path);
  out << "version: 1\ndevices: in_memory\ncamera:\n  source: synthetic\n"
      << "joystick:\n  source: remote\n  credentials: " << credentials << "\n  domain_id: " << teaching_domain
      << "\n  cyclone_config: " << LEASH_DDS_LOOPBACK_CONFIG << "\n"
      << "control:\n  rate_hz: 50\n  realtime_priority: 0\n  lock_memory: false\n  check_timeout_s: 2\n"
      << "  teaching: " << (teaching ? "true" : "false") << "\n" << (teaching ? "log:\n  level: debug\n" : "")
      << "memory:\n  file: " << (directory / "memory.leash").string() << "\n  autosave_period_s: 60\n"
      << "telemetry:\n  enabled: true\n  domain_id: " << kTelemetryDomain << "\n  cyclone_config: "
      << LEASH_DDS_LOOPBACK_CONFIG << "\n";
  return path.string();
}

/// The exit report's key=value lines.
std::map<std::string, std::string> report_of(const std::vector<std::string>& lines) {
  std::map<std::string, std::string> report;
  for (const std::string& line : lines) {
    const std::size_t equals = line.find('=');
    if (equals != std::string::npos && line.find(' ') == std::string::npos) {
      report[line.substr(0, equals)] = line.substr(equals + 1);
    }
  }
  return report;
}

std::uint64_t count(const std::map<std::string, std::string>& report, const std::string& key) {
  const auto found = report.find(key);
  REQUIRE(found != report.end());
  return std::stoull(found->second);
}

/// The runtime's lines up to the one that says it runs; false if it never did.
bool read_until_running(ChildProcess& runtime, std::vector<std::string>& lines) {
  std::string line;
  while (runtime.read_line(line, kHandshakeTimeout_s)) {
    lines.push_back(line);
    if (line.find("running at") != std::string::npos) return true;
  }
  return false;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

}  // namespace

TEST_CASE("leash_runtime takes its teaching joystick from remote teaching and accepts only the teacher") {
  const std::string credentials = make_credentials("credentials-152");
  const std::string config = write_config(std::string(LEASH_TEST_OUT) + "/runtime-152", credentials);
  ChildProcess runtime({"/bin/sh", "-c",
                        "exec " + std::string(LEASH_RUNTIME_EXE) + " run --config " + config + " --duration-s 60 2>&1"});
  std::vector<std::string> lines;
  std::string line;
  const bool running = read_until_running(runtime, lines);
  INFO(joined(lines));
  REQUIRE(running);
  CHECK(joined(lines).find("joystick: remote teaching on DDS domain 152") != std::string::npos);

  ChildProcess stats({LEASH_TELEMETRY_TOOL, "echo", "--topics", "rt/leash/telemetry_stats", "--domain-id",
                      std::to_string(kTelemetryDomain), "--dds-config", LEASH_DDS_LOOPBACK_CONFIG, "--ready",
                      "--timeout", "60", "--until-stdin-closes"});
  REQUIRE(read_until_ready(stats, kHandshakeTimeout_s));

  // 1 s of commands from a participant without credentials: it never matches, nothing reaches the runtime.
  ChildProcess plain(sender(kTeachingDomain, "", 0.0, {"0.8,0,0,0@0*20"}));
  CHECK(plain.wait(kProcessTimeout_s) == 0);

  // The teacher: 5 refused (turn 1.5), then 2 s of a turn of 0.8, beyond the controller's dead zone.
  const auto start = std::chrono::steady_clock::now();
  ChildProcess teacher(sender(kTeachingDomain, credentials, kHandshakeTimeout_s, {"1.5,0,0,0@0*5", "0.8,0,0,0@0*40"}));
  REQUIRE(teacher.read_line(line, kHandshakeTimeout_s));
  CHECK(line == "{\"matched\":true}");
  const double matched_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(teacher.wait(kProcessTimeout_s) == 0);

  // The runtime's telemetry (the other domain) carries the remote joystick's counts.
  std::uint64_t accepted_in_stats = 0;
  while (accepted_in_stats == 0 && stats.read_line(line, kHandshakeTimeout_s)) {
    const nlohmann::json message = nlohmann::json::parse(line, nullptr, false);
    if (message.is_object() && message.contains("data")) {
      accepted_in_stats = message["data"]["remote_accepted"].get<std::uint64_t>();
    }
  }
  stats.close_stdin();
  CHECK(stats.wait(kProcessTimeout_s) == 0);

  REQUIRE(::kill(runtime.pid(), SIGTERM) == 0);
  while (runtime.read_line(line, kProcessTimeout_s)) lines.push_back(line);
  CHECK(runtime.wait(kProcessTimeout_s) == 0);
  INFO(joined(lines));
  const std::map<std::string, std::string> report = report_of(lines);
  const std::uint64_t received = count(report, "remote_received");
  const std::uint64_t refused = count(report, "remote_refused_out_of_range");
  const std::uint64_t accepted = count(report, "remote_accepted");
  const std::uint64_t taught = count(report, "taught_steps");
  // Only the teacher's 45 can have arrived (the plain sender's 20 would make more); best effort may lose a few.
  CHECK(received <= 45);
  CHECK(received >= 35);
  CHECK(refused >= 1);
  CHECK(refused <= 5);
  CHECK(accepted >= 30);
  CHECK(accepted <= 40);
  // 2 s of turning at 50 Hz is about 100 steps the teacher corrected.
  CHECK(taught >= 50);
  CHECK(accepted_in_stats > 0);
  CHECK(accepted_in_stats <= accepted);
  std::printf("runtime remote teaching: matched %.3f s after the sender started; received %llu, refused %llu, "
              "accepted %llu, taught steps %llu, accepted in telemetry_stats %llu\n",
              matched_s, static_cast<unsigned long long>(received), static_cast<unsigned long long>(refused),
              static_cast<unsigned long long>(accepted), static_cast<unsigned long long>(taught),
              static_cast<unsigned long long>(accepted_in_stats));
}

TEST_CASE("leash_runtime with remote teaching and missing credentials names the file and does not start") {
  const std::string empty = std::string(LEASH_TEST_OUT) + "/no-credentials-152";
  std::filesystem::create_directories(empty);
  const std::string config = write_config(std::string(LEASH_TEST_OUT) + "/runtime-152-refused", empty);
  ChildProcess runtime({"/bin/sh", "-c", "exec " + std::string(LEASH_RUNTIME_EXE) + " run --config " + config + " 2>&1"});
  std::vector<std::string> lines;
  std::string line;
  while (runtime.read_line(line, kProcessTimeout_s)) lines.push_back(line);
  CHECK(runtime.wait(kProcessTimeout_s) == 1);
  INFO(joined(lines));
  CHECK(joined(lines).find("configure: joystick remote: ") != std::string::npos);
  CHECK(joined(lines).find(empty + "/ca.pem") != std::string::npos);
}

TEST_CASE("leash_runtime: the DDS process killed while teaching remotely is a teacher lost, then teaching resumes") {
  constexpr std::uint32_t kDomain = 153;
  const std::string credentials = make_credentials("credentials-153");
  const std::string config = write_config(std::string(LEASH_TEST_OUT) + "/runtime-153", credentials, kDomain, true);
  ChildProcess runtime({"/bin/sh", "-c",
                        "exec " + std::string(LEASH_RUNTIME_EXE) + " run --config " + config + " --duration-s 60 2>&1"});
  std::vector<std::string> lines;
  REQUIRE(read_until_running(runtime, lines));
  // "joystick: remote teaching read on DDS domain 153 from process PID (...)"
  const std::string text = joined(lines);
  const std::size_t at = text.find("remote teaching read on DDS domain 153 from process ");
  INFO(text);
  REQUIRE(at != std::string::npos);
  const pid_t dds_process = std::stoi(text.substr(at + std::string("remote teaching read on DDS domain 153 from process ").size()));

  // 10 s of a turn of 0.8 from the teacher; 3 s in, the DDS process is killed.
  ChildProcess teacher(sender(kDomain, credentials, kHandshakeTimeout_s, {"0.8,0,0,0@0*200"}));
  std::string line;
  REQUIRE(teacher.read_line(line, kHandshakeTimeout_s));
  REQUIRE(line == "{\"matched\":true}");
  std::this_thread::sleep_for(std::chrono::seconds(3));
  REQUIRE(::kill(dds_process, SIGKILL) == 0);
  CHECK(teacher.wait(kProcessTimeout_s) == 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the teacher's silence, seen

  REQUIRE(::kill(runtime.pid(), SIGTERM) == 0);
  while (runtime.read_line(line, kProcessTimeout_s)) lines.push_back(line);
  CHECK(runtime.wait(kProcessTimeout_s) == 0);
  const std::string all = joined(lines);
  INFO(all);
  const std::map<std::string, std::string> report = report_of(lines);
  CHECK(count(report, "telemetry_process_starts") == 2);
  CHECK(count(report, "telemetry_process_exits") == 1);
  CHECK(count(report, "supervisor_teacher_lost_steps") > 0);
  // The supervisor's story: no teacher yet (teacher lost), the teacher joins (running), the DDS process dies
  // (teacher lost), the next one delivers the teacher's commands again (running), the teacher stops.
  std::vector<std::string> transitions;
  for (const std::string& entry : lines) {
    const std::size_t arrow = entry.find(" -> ");
    if (entry.find("supervisor: ") != std::string::npos && arrow != std::string::npos) {
      transitions.push_back(entry.substr(arrow + 4, entry.find(',', arrow) - arrow - 4));
    }
  }
  CHECK(transitions == std::vector<std::string>{"teacher_lost", "running", "teacher_lost", "running", "teacher_lost"});
  CHECK(all.find("the DDS process ended 1 times (0 hung)") != std::string::npos);
}
