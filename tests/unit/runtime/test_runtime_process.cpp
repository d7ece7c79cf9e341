// leash_runtime as a process, on in-memory devices and the synthetic camera: killed with SIGKILL at random
// moments while it autosaves, its memory file always loads as the network it was given; SIGTERM stops the motors
// (zero velocity, then idle) before it saves and exits 0; SIGUSR1 saves; a corrupt memory refuses the start and
// is left untouched; a config error names key and file; `check` prints the table and fails on a missing camera.
#include <catch2/catch.hpp>

#include <signal.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "host/memory_file/network_file.hpp"
#include "host/memory_file/read_file.hpp"
#include "host/runtime/memory_store.hpp"
#include "tests/support/child_process.hpp"
#include "tests/unit/memory/network_fixture.hpp"
#include "tests/unit/memory/temporary_directory.hpp"

using namespace leash;
using namespace leash::test;

namespace {

struct ConfigOptions {
  std::string camera = "  source: synthetic\n";
  std::string joystick{};  ///< the joystick section's lines, if any
  double autosave_period_s = 0.02;
  bool teaching = false;
  std::string log_level = "info";
};

std::filesystem::path write_config(const TemporaryDirectory& directory, const ConfigOptions& options = {}) {
  const std::filesystem::path path = directory / "robot.yaml";
  std::ofstream out(path);
  out << "version: 1\ndevices: in_memory\ncamera:\n" << options.camera;
  if (!options.joystick.empty()) out << "joystick:\n" << options.joystick;
  out
      << "control:\n  rate_hz: 50\n  realtime_priority: 0\n  lock_memory: false\n  check_timeout_s: 2\n"
      << "  teaching: " << (options.teaching ? "true" : "false") << "\n"
      << "memory:\n  file: " << (directory / "memory.leash").string()
      << "\n  autosave_period_s: " << options.autosave_period_s << "\n"
      << "log:\n  level: " << options.log_level << "\n";
  return path;
}

/// The runtime with its stderr on the same pipe as its stdout (exec: the pid is the runtime's own).
std::unique_ptr<ChildProcess> start_runtime(const std::string& command, const std::filesystem::path& config) {
  return std::make_unique<ChildProcess>(std::vector<std::string>{
      "/bin/sh", "-c", "exec " + std::string(LEASH_RUNTIME_EXE) + " " + command + " --config " + config.string() + " 2>&1"});
}

/// Reads lines until one contains `wanted` (true) or the output ends or timeout_s passes (false); all lines read
/// are appended to `lines`.
bool read_until(ChildProcess& child, const std::string& wanted, std::vector<std::string>& lines, double timeout_s) {
  std::string line;
  while (child.read_line(line, timeout_s)) {
    lines.push_back(line);
    if (line.find(wanted) != std::string::npos) return true;
  }
  return false;
}

std::vector<std::string> read_all(ChildProcess& child, double timeout_s) {
  std::vector<std::string> lines;
  read_until(child, "\x01never", lines, timeout_s);
  return lines;
}

std::ptrdiff_t index_of(const std::vector<std::string>& lines, const std::string& wanted) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find(wanted) != std::string::npos) return static_cast<std::ptrdiff_t>(i);
  }
  return -1;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

std::size_t temporaries_in(const TemporaryDirectory& directory) {
  std::size_t count = 0;
  for (const std::string& name : directory.entries_except("memory.leash")) count += name.find(".tmp-") != std::string::npos;
  return count;
}

}  // namespace

TEST_CASE("Killed with SIGKILL at random moments of autosaving, the memory file always loads whole") {
  TemporaryDirectory directory;
  const std::filesystem::path config = write_config(directory);
  auto original = std::make_unique<runtime::RuntimeNetwork>();
  learn(*original, NetworkRecipe{200, 600, 300, 7});
  REQUIRE(runtime::save_memory(directory / "memory.leash", *original).ok());

  std::mt19937 random(6);
  std::uniform_int_distribution<int> delay_ms(0, 400);
  constexpr int kKills = 30;
  std::size_t temporaries_left = 0;
  for (int kill = 0; kill < kKills; ++kill) {
    auto child = start_runtime("run", config);
    std::vector<std::string> lines;
    REQUIRE(read_until(*child, "running at", lines, 10.0));
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(random)));
    REQUIRE(::kill(child->pid(), SIGKILL) == 0);
    CHECK(child->wait(5.0) == -1);  // died by the signal
    temporaries_left += temporaries_in(directory);
    auto loaded = std::make_unique<runtime::RuntimeNetwork>();
    const FileStatus status = load_network(directory / "memory.leash", *loaded);
    INFO("kill " << kill << ": " << status.message);
    REQUIRE(status.ok());
    require_same_network(*original, *loaded);
  }
  // A clean start sweeps what the kills left, autosaves meanwhile, and ends with none left.
  auto child = start_runtime("run", config);
  std::vector<std::string> lines;
  REQUIRE(read_until(*child, "running at", lines, 10.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  REQUIRE(::kill(child->pid(), SIGTERM) == 0);
  const std::vector<std::string> rest = read_all(*child, 10.0);
  CHECK(child->wait(5.0) == 0);
  CHECK(temporaries_in(directory) == 0);
  CHECK(index_of(rest, "autosaves=0") < 0);
  WARN(kKills << " kills; temporaries of interrupted saves found after them: " << temporaries_left);
}

TEST_CASE("SIGTERM stops the motors, zero velocity then idle, before the memory is saved and the process exits 0") {
  TemporaryDirectory directory;
  const std::filesystem::path config = write_config(directory, {.autosave_period_s = 3600.0});
  auto child = start_runtime("run", config);
  std::vector<std::string> lines;
  REQUIRE(read_until(*child, "running at", lines, 10.0));
  CHECK(index_of(lines, "starting with an empty memory") >= 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  REQUIRE(::kill(child->pid(), SIGTERM) == 0);
  const std::vector<std::string> rest = read_all(*child, 10.0);
  REQUIRE(child->wait(5.0) == 0);
  INFO(joined(rest));
  const std::ptrdiff_t stopped = index_of(rest, "motors stopped (zero velocity, then idle)");
  const std::ptrdiff_t saved = index_of(rest, "memory: saved");
  REQUIRE(stopped >= 0);
  REQUIRE(saved > stopped);
  CHECK(index_of(rest, "wheels_idle=1") > saved);
  CHECK(index_of(rest, "wheels_left_radps=0.000") > saved);
  CHECK(index_of(rest, "wheels_right_radps=0.000") > saved);
  CHECK(index_of(rest, "wheels_stops=0") < 0);
  auto loaded = std::make_unique<runtime::RuntimeNetwork>();
  CHECK(load_network(directory / "memory.leash", *loaded).ok());
}

TEST_CASE("The supervisor's verdict reaches the report: teaching without a joystick never drives") {
  TemporaryDirectory directory;
  for (const bool teaching : {false, true}) {
    auto child = start_runtime("run", write_config(directory, {.autosave_period_s = 3600.0, .teaching = teaching}));
    std::vector<std::string> lines;
    REQUIRE(read_until(*child, "running at", lines, 10.0));
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    REQUIRE(::kill(child->pid(), SIGTERM) == 0);
    const std::vector<std::string> rest = read_all(*child, 10.0);
    CHECK(child->wait(5.0) == 0);
    INFO(joined(rest));
    // The in-memory joystick is unplugged: fine without a teaching session, teacher_lost in one.
    if (teaching) {
      CHECK(index_of(rest, "supervisor_running_steps=0") >= 0);
      CHECK(index_of(rest, "supervisor_teacher_lost_steps=0") < 0);
    } else {
      CHECK(index_of(rest, "supervisor_running_steps=0") < 0);
      CHECK(index_of(rest, "supervisor_teacher_lost_steps=0") >= 0);
    }
  }
}

TEST_CASE("log.level: debug names every supervisor transition, error leaves a clean run silent but for its report") {
  TemporaryDirectory directory;
  const auto run_for_a_second = [&](const std::string& level) {
    auto child = start_runtime("run --duration-s 1", write_config(directory, {.autosave_period_s = 3600.0,
                                                                               .log_level = level}));
    std::vector<std::string> lines = read_all(*child, 10.0);
    CHECK(child->wait(5.0) == 0);
    return lines;
  };
  const std::vector<std::string> debug = run_for_a_second("debug");
  INFO(joined(debug));
  CHECK(index_of(debug, "leash_runtime: debug: supervisor: starting -> running, motors drive") >= 0);
  CHECK(index_of(debug, "leash_runtime: running at") >= 0);
  const std::vector<std::string> quiet = run_for_a_second("error");
  INFO(joined(quiet));
  CHECK(index_of(quiet, "leash_runtime:") < 0);
  CHECK(index_of(quiet, "steps=") >= 0);
}

TEST_CASE("SIGUSR1 saves the memory at once") {
  TemporaryDirectory directory;
  const std::filesystem::path config = write_config(directory, {.autosave_period_s = 3600.0});
  auto child = start_runtime("run", config);
  std::vector<std::string> lines;
  REQUIRE(read_until(*child, "running at", lines, 10.0));
  REQUIRE_FALSE(std::filesystem::exists(directory / "memory.leash"));
  REQUIRE(::kill(child->pid(), SIGUSR1) == 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!std::filesystem::exists(directory / "memory.leash") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  CHECK(std::filesystem::exists(directory / "memory.leash"));
  REQUIRE(::kill(child->pid(), SIGTERM) == 0);
  const std::vector<std::string> rest = read_all(*child, 10.0);
  CHECK(child->wait(5.0) == 0);
  CHECK(index_of(rest, "autosaves=1") >= 0);
}

TEST_CASE("A corrupt memory file refuses the start with exit code 3 and is not overwritten") {
  TemporaryDirectory directory;
  const std::filesystem::path config = write_config(directory);
  {
    std::ofstream out(directory / "memory.leash", std::ios::binary);
    out << "LEASH but not a network";
  }
  auto child = start_runtime("run", config);
  const std::vector<std::string> lines = read_all(*child, 10.0);
  CHECK(child->wait(5.0) == 3);
  INFO(joined(lines));
  CHECK(index_of(lines, "memory: refusing to start, the file is kept as it is") >= 0);
  const FileBytes after = read_file(directory / "memory.leash", 1024);
  CHECK(std::string(after.bytes.begin(), after.bytes.end()) == "LEASH but not a network");
}

TEST_CASE("A config error exits 2 naming the file, the line and the key") {
  TemporaryDirectory directory;
  const std::filesystem::path config = directory / "robot.yaml";
  {
    std::ofstream out(config);
    out << "version: 1\ndevices: in_memory\ncamera:\n  source: synthetic\nmemory:\n  file: m\n  autosave_s: 5\n";
  }
  auto child = start_runtime("run", config);
  const std::vector<std::string> lines = read_all(*child, 10.0);
  CHECK(child->wait(5.0) == 2);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].find("leash_runtime: " + config.string() + ":7: memory.autosave_s: unknown key") == 0);
}

TEST_CASE("check prints a status table of every device and exits 0 when all are ok") {
  TemporaryDirectory directory;
  auto child = start_runtime("check", write_config(directory));
  const std::vector<std::string> lines = read_all(*child, 10.0);
  CHECK(child->wait(5.0) == 0);
  INFO(joined(lines));
  const std::ptrdiff_t header = index_of(lines, "device");
  REQUIRE(header >= 0);
  for (const char* device : {"compass", "pan_servo", "ultrasonic", "gripper", "wheels", "joystick", "camera"}) {
    const std::ptrdiff_t row = index_of(lines, std::string(device) + " ");
    REQUIRE(row > header);
    CHECK(lines[static_cast<std::size_t>(row)].find(" ok ") != std::string::npos);
  }
  CHECK(index_of(lines, "1.000 rad") > header);  // the in-memory compass's heading
}

TEST_CASE("A missing evdev gamepad is named and the robot does not start") {
  TemporaryDirectory directory;
  const std::filesystem::path config =
      write_config(directory, {.joystick = "  source: evdev\n  device: /dev/input/event-leash-missing\n"});
  auto child = start_runtime("run", config);
  const std::vector<std::string> lines = read_all(*child, 10.0);
  CHECK(child->wait(5.0) == 1);
  INFO(joined(lines));
  CHECK(index_of(lines, "configure: joystick /dev/input/event-leash-missing: no such device") >= 0);
}

TEST_CASE("check and run name a missing camera device and exit 1") {
  TemporaryDirectory directory;
  const std::filesystem::path config =
      write_config(directory, {.camera = "  source: v4l2\n  device: /dev/video-leash-missing\n"});
  for (const char* command : {"check", "run"}) {
    auto child = start_runtime(command, config);
    const std::vector<std::string> lines = read_all(*child, 10.0);
    CHECK(child->wait(5.0) == 1);
    INFO(joined(lines));
    CHECK(index_of(lines, "configure: camera /dev/video-leash-missing: no such device") >= 0);
  }
}
