// Remote teaching over DDS Security on loopback (docs/telemetry.md, "Remote teaching"), its robot's end as on the
// robot: the reader in a DDS process of its own (leash_telemetry_bridge, started by a TelemetryBridge here), the
// RemoteJoystick in this process over their shared memory, the senders in other processes. Each test makes fresh credentials and has its
// own domain ids (140-150); every wait is bounded.

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <linux/input.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "firmware/control/teaching.hpp"
#include "hal/linux/monotonic_clock.hpp"
#include "host/telemetry/remote_joy_reader.hpp"
#include "host/telemetry/remote_joystick.hpp"
#include "host/telemetry/telemetry_bridge.hpp"
#include "host/telemetry/telemetry_publisher.hpp"
#include "tests/dds/loopback_capture.hpp"
#include "tests/dds/remote_teaching_support.hpp"
#include "tests/dds/subscriber_output.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/percentiles.hpp"

using namespace leash;
using namespace leash::telemetry;
using leash::test::ChildProcess;
using leash::test::read_until_ready;
using leash::test::LoopbackCapture;
using leash::test::kHandshakeTimeout_s;
using leash::test::kProcessTimeout_s;
using leash::test::make_credentials;
using leash::test::sender;

namespace {

/// A DDS process that reads remote teaching only.
BridgeParameters teaching_only(std::uint32_t domain_id, const std::string& credentials) {
  BridgeParameters parameters;
  parameters.program = LEASH_TELEMETRY_BRIDGE;
  parameters.telemetry = false;
  parameters.remote_teaching = {credentials, domain_id, LEASH_DDS_LOOPBACK_CONFIG};
  return parameters;
}

/// The robot's end: the DDS process and the control thread's joystick on its channel.
struct Robot {
  Robot(const BridgeParameters& parameters, const hal::Clock& clock)
      : bridge(parameters), joystick(bridge.remote_joy(), clock) {}
  TelemetryBridge bridge;
  RemoteJoystick joystick;
};

/// Fresh credentials, the robot's end reading remote teaching alone on `domain_id`, and a credentialed teacher
/// (remote_joy_sender) that has matched it and sends `sends`.
struct TeachingSession {
  TeachingSession(std::uint32_t domain_id, const std::vector<std::string>& sends)
      : credentials(make_credentials("credentials-" + std::to_string(domain_id))),
        robot(teaching_only(domain_id, credentials), clock),
        teacher(sender(domain_id, credentials, kHandshakeTimeout_s, sends)) {
    std::string line;
    REQUIRE(teacher.read_line(line, kHandshakeTimeout_s));
    REQUIRE(line == "{\"matched\":true}");
  }
  const hal::MonotonicClock clock;
  const std::string credentials;
  Robot robot;
  ChildProcess teacher;
};

/// Reads the joystick every 2 ms, handing each sample to `observe`, until it returns true or timeout_s passes;
/// the seconds it took, or -1 on timeout.
template <class Observe>
double read_until(RemoteJoystick& joystick, double timeout_s, Observe observe) {
  const auto start = std::chrono::steady_clock::now();
  while (true) {
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (observe(joystick.read())) return elapsed_s;
    if (elapsed_s > timeout_s) return -1.0;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

bool reads(const Sample<JoystickState>& sample, float turn_axis) {
  return sample.ok() && sample.value.axes[JoystickState::kTurnAxis] == turn_axis;
}

/// Whether the controller turns on this sample's account (firmware/control/controller.hpp's rule).
bool turns_the_robot(const Sample<JoystickState>& sample) {
  return sample.ok() && sample.value.connected &&
         teacher_turn(sample.value.axes[JoystickState::kTurnAxis], TeachingParameters{}).interaction;
}

}  // namespace

TEST_CASE("Senders without credentials get no command accepted, the teacher with them does") {
  constexpr std::uint32_t kDomain = 140;
  const std::string credentials = make_credentials("credentials-140");
  const std::string other_ca = make_credentials("credentials-140-other-ca");
  const hal::MonotonicClock clock;
  Robot robot(teaching_only(kDomain, credentials), clock);
  RemoteJoystick& joystick = robot.joystick;

  {
    // 3 s of valid, fresh commands each: a plain participant, and a teacher certified by another CA.
    ChildProcess plain(sender(kDomain, "", 0.0, {"0.5,0,0,0@0*60"}));
    ChildProcess stranger(sender(kDomain, other_ca, 0.0, {"0.5,0,0,0@0*60"}));
    bool any_ok = false;
    read_until(joystick, 3.5, [&](const Sample<JoystickState>& sample) {
      any_ok = any_ok || sample.ok();
      return false;
    });
    CHECK(plain.wait(kProcessTimeout_s) == 0);
    CHECK(stranger.wait(kProcessTimeout_s) == 0);
    CHECK_FALSE(any_ok);
    CHECK(joystick.matched_writers() == 0);
    CHECK(joystick.counters().received == 0);
    CHECK(joystick.read().status == SampleStatus::stale);
  }

  // The same commands from the teacher's credentials are accepted: the refusals above were the credentials.
  const auto start = std::chrono::steady_clock::now();
  ChildProcess teacher(sender(kDomain, credentials, kHandshakeTimeout_s, {"0.5,0,0,0@0*100"}));
  std::string line;
  REQUIRE(teacher.read_line(line, kHandshakeTimeout_s));
  CHECK(line == "{\"matched\":true}");
  const double matched_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double accepted_s = read_until(joystick, kHandshakeTimeout_s,
                                       [](const Sample<JoystickState>& sample) { return reads(sample, 0.5F); });
  REQUIRE(accepted_s >= 0.0);
  CHECK(joystick.counters().accepted > 0);
  CHECK(joystick.matched_writers() == 1);
  std::printf("remote teaching: sender started to matched %.3f s, to first accepted command %.3f s\n", matched_s,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

TEST_CASE("Out-of-range commands are refused and counted, and the last good value is kept") {
  constexpr std::uint32_t kDomain = 141;
  // A lead-in of good commands, then 10 each: turn axis 1.5, turn axis NaN, an unused axis at -1.01.
  TeachingSession session(kDomain, {"0.5,0,0,0@0*30", "1.5,0,0,0@0*10", "nan,0,0,0@0*10", "0.5,0,0,-1.01@0*10"});
  RemoteJoystick& joystick = session.robot.joystick;
  REQUIRE(read_until(joystick, kHandshakeTimeout_s, [](const Sample<JoystickState>& s) { return reads(s, 0.5F); }) >= 0.0);

  int out_of_range_reads = 0;
  bool other_value_read = false;
  read_until(joystick, 3.0, [&](const Sample<JoystickState>& sample) {
    if (sample.status == SampleStatus::out_of_range) {
      ++out_of_range_reads;
      other_value_read = other_value_read || sample.value.axes[JoystickState::kTurnAxis] != 0.5F ||
                         sample.value.axes[3] != 0.0F;
    }
    if (sample.ok()) other_value_read = other_value_read || sample.value.axes[JoystickState::kTurnAxis] != 0.5F;
    return false;
  });
  CHECK(session.teacher.wait(kProcessTimeout_s) == 0);
  CHECK(out_of_range_reads > 0);
  CHECK_FALSE(other_value_read);
  CHECK(joystick.counters().refused_out_of_range == 30);
  CHECK(joystick.read().value.axes[JoystickState::kTurnAxis] == 0.5F);
}

TEST_CASE("A command stamped 300 ms ago is ignored and counted, and the joystick reads stale") {
  constexpr std::uint32_t kDomain = 142;
  TeachingSession session(kDomain, {"0,0,0,0@0*30", "0.8,0,0,0@0.3*20"});
  RemoteJoystick& joystick = session.robot.joystick;
  REQUIRE(read_until(joystick, kHandshakeTimeout_s, [](const Sample<JoystickState>& s) { return reads(s, 0.0F); }) >= 0.0);

  bool old_command_read = false;
  bool turned = false;
  read_until(joystick, 3.0, [&](const Sample<JoystickState>& sample) {
    old_command_read = old_command_read || sample.value.axes[JoystickState::kTurnAxis] == 0.8F;
    turned = turned || turns_the_robot(sample);
    return false;
  });
  CHECK(session.teacher.wait(kProcessTimeout_s) == 0);
  CHECK_FALSE(old_command_read);
  CHECK_FALSE(turned);
  const RemoteJoystickCounters counters = joystick.counters();
  // Every old command read() took was ignored; one that a newer replaced before read() looked is not counted.
  CHECK(counters.ignored_stale > 0);
  CHECK(counters.ignored_stale <= 20);
  CHECK(joystick.read().status == SampleStatus::stale);
  std::printf("remote teaching: %llu of 20 commands stamped 300 ms ago ignored (the rest replaced before a read)\n",
              static_cast<unsigned long long>(counters.ignored_stale));
}

TEST_CASE("After a fresh command and silence the joystick stops turning the robot within 200 ms") {
  constexpr std::uint32_t kDomain = 143;
  TeachingSession session(kDomain, {"0.8,0,0,0@0*40"});
  RemoteJoystick& joystick = session.robot.joystick;
  REQUIRE(read_until(joystick, kHandshakeTimeout_s, [](const Sample<JoystickState>& s) { return turns_the_robot(s); }) >= 0.0);

  // Until the sender falls silent and after: no sample that turns the robot is older than 200 ms. Ages are taken
  // against the clock read just before read() (after it, a descheduled test would see an older sample than
  // read() judged) and, for the stop, just after it.
  double oldest_turning_age_s = 0.0;
  double stopped_after_s = -1.0;
  const auto silence_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (stopped_after_s < 0.0 && std::chrono::steady_clock::now() < silence_deadline) {
    const double before_s = session.clock.now_s();
    const Sample<JoystickState> sample = joystick.read();
    if (turns_the_robot(sample)) oldest_turning_age_s = std::max(oldest_turning_age_s, before_s - sample.stamp_s);
    if (sample.status == SampleStatus::stale) stopped_after_s = session.clock.now_s() - sample.stamp_s;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  REQUIRE(stopped_after_s >= 0.0);
  CHECK(session.teacher.wait(kProcessTimeout_s) == 0);
  CHECK(oldest_turning_age_s <= 0.2 + 1e-3);  // read() takes the wall clock and the control clock microseconds apart
  CHECK(stopped_after_s > 0.2);
  CHECK_FALSE(turns_the_robot(joystick.read()));
  CHECK(joystick.read().value.axes[JoystickState::kTurnAxis] == 0.8F);  // stale keeps the last value
  std::printf("remote teaching: stopped turning %.1f ms after the last command's stamp\n", stopped_after_s * 1e3);
}

TEST_CASE("leash_telemetry teach sends an evdev gamepad to the robot over DDS Security") {
  constexpr std::uint32_t kDomain = 144;
  const std::string credentials = make_credentials("credentials-144");
  const std::string pad = std::string(LEASH_TEST_OUT) + "/pad-144.fifo";
  std::filesystem::remove(pad);
  REQUIRE(::mkfifo(pad.c_str(), 0600) == 0);
  const hal::MonotonicClock clock;
  Robot robot(teaching_only(kDomain, credentials), clock);
  RemoteJoystick& joystick = robot.joystick;
  ChildProcess teach({LEASH_TELEMETRY_TOOL, "teach", "--device", pad, "--credentials", credentials, "--domain-id",
                      std::to_string(kDomain), "--dds-config", LEASH_DDS_LOOPBACK_CONFIG, "--ready", "--timeout", "60",
                      "--until-stdin-closes"});
  std::string line;
  REQUIRE(teach.read_line(line, kHandshakeTimeout_s));
  REQUIRE(line == "{\"ready\":true}");

  // teach opened the FIFO for reading, so opening it for writing succeeds at once.
  const int fd = ::open(pad.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  REQUIRE(fd >= 0);
  const auto send = [fd](std::uint16_t type, std::uint16_t code, std::int32_t value) {
    input_event event{};
    event.type = type;
    event.code = code;
    event.value = value;
    REQUIRE(::write(fd, &event, sizeof event) == static_cast<ssize_t>(sizeof event));
  };
  // Stick full left (the pipe has no absinfo: the 16-bit range applies) and the south button: turn +1, bit 0.
  send(EV_ABS, ABS_X, -32768);
  send(EV_KEY, BTN_SOUTH, 1);
  send(EV_SYN, SYN_REPORT, 0);
  std::vector<double> ages_s;
  std::vector<double> read_costs_s;
  double previous_stamp_s = 0.0;
  const double pressed_s = read_until(joystick, 5.0, [&](const Sample<JoystickState>& sample) {
    return reads(sample, 1.0F) && sample.value.buttons == 1U;
  });
  REQUIRE(pressed_s >= 0.0);
  // Commands keep coming at 20 Hz: their age when read() first sees each is the latency, sender to control loop.
  read_until(joystick, 3.0, [&](const Sample<JoystickState>& sample) {
    if (sample.ok() && sample.stamp_s != previous_stamp_s) {
      ages_s.push_back(clock.now_s() - sample.stamp_s);
      previous_stamp_s = sample.stamp_s;
    }
    const double before_s = clock.now_s();
    static_cast<void>(joystick.read());
    read_costs_s.push_back(clock.now_s() - before_s);
    return false;
  });
  send(EV_ABS, ABS_X, 32767);
  send(EV_KEY, BTN_SOUTH, 0);
  send(EV_SYN, SYN_REPORT, 0);
  CHECK(read_until(joystick, 5.0, [](const Sample<JoystickState>& s) { return reads(s, -1.0F) && s.value.buttons == 0U; }) >= 0.0);
  ::close(fd);
  teach.close_stdin();
  CHECK(teach.wait(kProcessTimeout_s) == 0);

  // 3 s at 20 Hz is 60 commands; a loaded machine may let a few be replaced before a read.
  REQUIRE(ages_s.size() >= 40);
  const test::Percentiles latency = test::percentiles(ages_s);
  const test::Percentiles read_cost = test::percentiles(read_costs_s);
  std::printf("remote teaching: %zu commands, latency sender stamp to read(): median %.2f ms, p99 %.2f ms, max %.2f ms\n",
              ages_s.size(), latency.median * 1e3, latency.p99 * 1e3, latency.max * 1e3);
  std::printf("remote teaching: read() on the control thread: median %.3f us, p99 %.3f us, max %.1f us (%zu reads)\n",
              read_cost.median * 1e6, read_cost.p99 * 1e6, read_cost.max * 1e6, read_costs_s.size());
}

TEST_CASE("A DDS process killed or stopped while teaching reads fault until the next one delivers commands") {
  constexpr std::uint32_t kDomain = 139;
  // 40 s of a turn of 0.5 at 20 Hz: the teacher outlives both interruptions and their security handshakes.
  TeachingSession session(kDomain, {"0.5,0,0,0@0*800"});
  RemoteJoystick& joystick = session.robot.joystick;
  const auto turning = [](const Sample<JoystickState>& sample) { return reads(sample, 0.5F); };
  REQUIRE(read_until(joystick, kHandshakeTimeout_s, turning) >= 0.0);
  for (const int signal : {SIGKILL, SIGSTOP}) {
    const pid_t victim = session.robot.bridge.status().pid;
    REQUIRE(::kill(victim, signal) == 0);
    // Killed: seen at the next look (20 ms). Stopped: once its heartbeat has been still for hang_after_s (1 s).
    const double fault_s = read_until(joystick, 5.0, [](const Sample<JoystickState>& s) {
      return s.status == SampleStatus::fault;
    });
    CHECK(fault_s >= 0.0);
    CHECK(fault_s < (signal == SIGKILL ? 0.5 : 2.0));
    const double back_s = read_until(joystick, kHandshakeTimeout_s, turning);
    REQUIRE(back_s >= 0.0);
    CHECK(session.robot.bridge.status().pid != victim);
    std::printf("remote teaching: DDS process %s: joystick fault after %.3f s, commands back %.3f s later\n",
                signal == SIGKILL ? "killed" : "stopped", fault_s, back_s);
  }
  const BridgeStatus status = session.robot.bridge.status();
  CHECK(status.starts == 3);
  CHECK(status.exits == 2);
  CHECK(status.hangs == 1);
  CHECK(joystick.counters().accepted > 0);
}

TEST_CASE("Remote teaching refuses to run without its credentials or its gamepad") {
  RemoteJoyChannel channel;
  const ParticipantParameters plain{145, LEASH_DDS_LOOPBACK_CONFIG, {}};
  CHECK_THROWS_WITH(RemoteJoyReader(plain, channel), Catch::Contains("needs DDS Security credentials"));
  CHECK_FALSE(channel.reader_up.load());
  CHECK_THROWS_WITH(TelemetryBridge(teaching_only(145, "")), Catch::Contains("nothing to do"));

  // Missing files are named before any process starts.
  const std::string empty = std::string(LEASH_TEST_OUT) + "/no-credentials";
  std::filesystem::create_directories(empty);
  CHECK_THROWS_WITH(TelemetryBridge(teaching_only(145, empty)), Catch::Contains("identity CA " + empty + "/ca.pem"));

  const std::string credentials = make_credentials("credentials-145");
  ChildProcess no_pad({LEASH_TELEMETRY_TOOL, "teach", "--device", "/dev/input/leash-no-such-pad", "--credentials",
                       credentials, "--domain-id", "145", "--dds-config", LEASH_DDS_LOOPBACK_CONFIG, "--timeout", "5"});
  CHECK(no_pad.wait(kProcessTimeout_s) == 2);
}

TEST_CASE("Telemetry and remote teaching run in one DDS process on two domains and never on one") {
  constexpr std::uint32_t kTelemetryDomain = 146;
  constexpr std::uint32_t kTeachingDomain = 147;
  const std::string credentials = make_credentials("credentials-147");
  const hal::MonotonicClock clock;
  BridgeParameters both = teaching_only(kTeachingDomain, credentials);
  both.telemetry = true;
  both.participant.domain_id = kTelemetryDomain;
  both.participant.config_file = LEASH_DDS_LOOPBACK_CONFIG;
  BridgeParameters one_domain = both;
  one_domain.remote_teaching.domain_id = kTelemetryDomain;
  CHECK_THROWS_WITH(TelemetryBridge(one_domain), Catch::Contains("two DDS domains, both are 146"));
  Robot robot(both, clock);
  RemoteJoystick& joystick = robot.joystick;

  ChildProcess echo({LEASH_TELEMETRY_TOOL, "echo", "--topics", "rt/leash/telemetry_stats", "--domain-id",
                     std::to_string(kTelemetryDomain), "--dds-config", LEASH_DDS_LOOPBACK_CONFIG, "--ready",
                     "--timeout", "30", "--until-stdin-closes"});
  ChildProcess teacher(sender(kTeachingDomain, credentials, kHandshakeTimeout_s, {"0.5,0,0,0@0*40"}));
  std::string line;
  REQUIRE(read_until_ready(echo, kHandshakeTimeout_s));
  CHECK(read_until(joystick, kHandshakeTimeout_s, [](const Sample<JoystickState>& s) { return reads(s, 0.5F); }) >= 0.0);
  // The plain telemetry carries the counts of the secure joystick.
  std::uint64_t accepted_in_stats = 0;
  while (accepted_in_stats == 0 && echo.read_line(line, kHandshakeTimeout_s)) {
    const nlohmann::json message = nlohmann::json::parse(line, nullptr, false);
    if (message.is_object() && message.contains("data")) {
      accepted_in_stats = message["data"]["remote_accepted"].get<std::uint64_t>();
      CHECK(message["data"]["remote_refused_out_of_range"] == 0);
    }
  }
  CHECK(accepted_in_stats > 0);
  CHECK(accepted_in_stats <= joystick.counters().accepted);
  echo.close_stdin();
  CHECK(echo.wait(kProcessTimeout_s) == 0);
  CHECK(teacher.wait(kProcessTimeout_s) == 0);
}

TEST_CASE("The teaching commands are encrypted on the wire while plain telemetry is not") {
  constexpr std::uint32_t kTeachingDomain = 148;
  constexpr std::uint32_t kTelemetryDomain = 149;
  // A turn axis whose 4 bytes are unlikely anywhere else on lo.
  constexpr float kMarker = 0.3183099F;
  std::vector<std::uint8_t> marker(sizeof kMarker);
  std::memcpy(marker.data(), &kMarker, sizeof kMarker);

  LoopbackCapture teaching_wire(marker);
  {
    TeachingSession session(kTeachingDomain, {"0.3183099,0,0,0@0*20"});
    RemoteJoystick& joystick = session.robot.joystick;
    CHECK(read_until(joystick, kHandshakeTimeout_s, [](const Sample<JoystickState>& s) { return reads(s, kMarker); }) >= 0.0);
    CHECK(session.teacher.wait(kProcessTimeout_s) == 0);  // all 20 sent
    CHECK(joystick.counters().accepted > 0);
  }
  teaching_wire.stop();
  CHECK(teaching_wire.drops() == 0);
  CHECK(teaching_wire.packets() > 0);
  CHECK(teaching_wire.matches() == 0);

  // The control: the same value as the plain telemetry's joystick axis is there to be seen.
  LoopbackCapture telemetry_wire(marker);
  {
    PublisherParameters telemetry;
    telemetry.participant.domain_id = kTelemetryDomain;
    telemetry.participant.config_file = LEASH_DDS_LOOPBACK_CONFIG;
    TelemetryPublisher publisher(telemetry);
    ChildProcess echo({LEASH_TELEMETRY_TOOL, "echo", "--topics", "rt/leash/joy", "--domain-id",
                       std::to_string(kTelemetryDomain), "--dds-config", LEASH_DDS_LOOPBACK_CONFIG, "--ready",
                       "--timeout", "30", "--until-stdin-closes"});
    std::string line;
    REQUIRE(read_until_ready(echo, kHandshakeTimeout_s));
    StreamSample sample;
    sample.joystick_axes = {kMarker, 0.0F, 0.0F, 0.0F};
    REQUIRE(publisher.publish(sample));
    REQUIRE(publisher.wait_until_drained(2.0));
    REQUIRE(echo.read_line(line, kHandshakeTimeout_s));
    CHECK(line.find("rt/leash/joy") != std::string::npos);
    echo.close_stdin();
    CHECK(echo.wait(kProcessTimeout_s) == 0);
  }
  telemetry_wire.stop();
  CHECK(telemetry_wire.drops() == 0);
  CHECK(telemetry_wire.matches() > 0);
  std::printf("remote teaching: marker in %llu of %llu packets on lo while teaching, in %llu of %llu with plain "
              "telemetry (drops %llu, %llu)\n",
              static_cast<unsigned long long>(teaching_wire.matches()),
              static_cast<unsigned long long>(teaching_wire.packets()),
              static_cast<unsigned long long>(telemetry_wire.matches()),
              static_cast<unsigned long long>(telemetry_wire.packets()),
              static_cast<unsigned long long>(teaching_wire.drops()),
              static_cast<unsigned long long>(telemetry_wire.drops()));
}

TEST_CASE("leash_telemetry teach-listen prints what the robot accepts and refuses") {
  constexpr std::uint32_t kDomain = 150;
  const std::string credentials = make_credentials("credentials-150");
  ChildProcess listen({LEASH_TELEMETRY_TOOL, "teach-listen", "--credentials", credentials, "--domain-id",
                       std::to_string(kDomain), "--dds-config", LEASH_DDS_LOOPBACK_CONFIG, "--timeout", "30",
                       "--until-stdin-closes"});
  ChildProcess teacher(sender(kDomain, credentials, kHandshakeTimeout_s,
                              {"0.25,0,0,0@0*20", "2,0,0,0@0*5", "0.5,0,0,0@0.3*5"}));
  std::string line;
  REQUIRE(teacher.read_line(line, kHandshakeTimeout_s));
  REQUIRE(line == "{\"matched\":true}");
  CHECK(teacher.wait(kProcessTimeout_s) == 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  listen.close_stdin();
  std::vector<std::string> lines;
  while (listen.read_line(line, 10.0)) lines.push_back(line);
  CHECK(listen.wait(kProcessTimeout_s) == 0);
  REQUIRE(lines.size() >= 4);
  std::vector<nlohmann::json> states;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) states.push_back(nlohmann::json::parse(lines[i]));
  const nlohmann::json totals = nlohmann::json::parse(lines.back());
  CHECK(states.front() == nlohmann::json::parse(R"({"status":"stale","axes":[0,0,0,0],"buttons":0,"age_ms":null})"));
  const auto has = [&](const std::string& status, double first_axis) {
    return std::any_of(states.begin(), states.end(), [&](const nlohmann::json& state) {
      return state["status"] == status && state["axes"][0] == first_axis && state["age_ms"].is_number();
    });
  };
  CHECK(has("ok", 0.25));
  CHECK(has("out_of_range", 0.25));
  CHECK(states.back()["status"] == "stale");
  CHECK(states.back()["axes"][0] == 0.25);
  // The 5 refused follow 20 good ones, so none of them is lost to the handshake's last steps.
  CHECK(totals["refused_out_of_range"] == 5);
  CHECK(totals["accepted"].get<int>() >= 1);
}
