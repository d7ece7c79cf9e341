// leash_runtime's config: the default file reads, absent optional keys keep their defaults, and every kind of
// error (missing key, wrong type, unknown key, value out of range, bad YAML, missing file) names the file, the line
// and the key.
#include <catch2/catch.hpp>

#include <array>
#include <string>

#include "host/runtime/runtime_config.hpp"

using namespace leash;
using namespace leash::runtime;

namespace {

const char* const kMinimal = R"(version: 1
can:
  interface: vcan0
camera:
  source: shared_frame
  frame_file: /tmp/frames
memory:
  file: /tmp/memory.leash
)";

std::string error_of(const std::string& yaml) {
  const ConfigLoad load = parse_config(yaml, "robot.yaml");
  REQUIRE_FALSE(load.ok());
  return load.error;
}

}  // namespace

TEST_CASE("The default config file reads with the values it writes down") {
  const ConfigLoad load = load_config(LEASH_DEFAULT_CONFIG);
  INFO(load.error);
  REQUIRE(load.ok());
  const RuntimeConfig& config = load.config;
  CHECK(config.devices == DeviceBackend::can);
  CHECK(config.can_interface == "can0");
  CHECK(config.node_ids.left_axis == 0);
  CHECK(config.node_ids.right_axis == 1);
  CHECK(config.node_ids.io_node == 8);
  CHECK(config.camera.source == CameraSource::v4l2);
  CHECK(config.camera.device == "/dev/video0");
  CHECK(config.control.rate_hz == 20.0);
  CHECK(config.control.realtime_priority == 50);
  CHECK(config.memory.file == "/var/lib/leash/memory.leash");
  CHECK(config.memory.autosave_period_s == 60.0);
  CHECK_FALSE(config.telemetry.enabled);
  CHECK(config.controller.navigator.heading.cruise_speed_mps == 0.15F);
  CHECK(config.controller.drive.wheel_radius_m == 0.035F);
}

TEST_CASE("Keys left out keep their documented defaults") {
  const ConfigLoad load = parse_config(kMinimal, "robot.yaml");
  INFO(load.error);
  REQUIRE(load.ok());
  CHECK(load.config.path == "robot.yaml");
  CHECK(load.config.can_interface == "vcan0");
  CHECK(load.config.camera.source == CameraSource::shared_frame);
  CHECK(load.config.camera.frame_file == "/tmp/frames");
  CHECK(load.config.control.rate_hz == 20.0);
  CHECK(load.config.control.check_timeout_s == 3.0);
  CHECK_FALSE(load.config.control.teaching);
  CHECK(load.config.memory.autosave_period_s == 60.0);
  CHECK(load.config.controller.navigator.place_recruitment_floor == 0.4F);
  CHECK(load.config.controller.navigator.panorama_weight == 0.5F);
  CHECK(load.config.controller.navigator.steering_blend == 0.25F);
  CHECK(load.config.controller.navigator.steering_window_rad == 1.0F);
  CHECK(load.config.controller.navigator.heading.full_rate_turn_around);
  CHECK(load.config.controller.heading_estimator.compass_time_constant_s == 1.0F);
  CHECK(load.config.controller.navigator.network.inhibition.gripper_contexts);
  CHECK(load.config.controller.navigator.network.inhibition.width_specific_couples);
  CHECK(load.config.controller.navigator.copy_known_places);
  CHECK(load.config.controller.teaching.dead_zone == 0.15F);
}

TEST_CASE("Tuned controller parameters reach the controller's parameter structs") {
  const ConfigLoad load = parse_config(std::string(kMinimal) + R"(controller:
  cruise_speed_mps: 0.1
  full_rate_turn_around: false
  joystick_dead_zone: 0.2
  track_width_m: 0.3
  panorama_weight: 0.7
  steering_blend: 0.1
  steering_window_rad: 1.2
  heading_time_constant_s: 1.5
  model: leash-gripper_contexts-width_specific_couples
control:
  rate_hz: 50
  teaching: true
telemetry:
  enabled: true
  domain_id: 42
  cyclone_config: /etc/leash/dds.xml
)",
                                       "robot.yaml");
  INFO(load.error);
  REQUIRE(load.ok());
  CHECK(load.config.controller.navigator.heading.cruise_speed_mps == 0.1F);
  CHECK_FALSE(load.config.controller.navigator.heading.full_rate_turn_around);
  CHECK(load.config.controller.teaching.dead_zone == 0.2F);
  CHECK(load.config.controller.drive.track_width_m == 0.3F);
  CHECK(load.config.controller.navigator.panorama_weight == 0.7F);
  CHECK(load.config.controller.navigator.steering_blend == 0.1F);
  CHECK(load.config.controller.navigator.steering_window_rad == 1.2F);
  CHECK(load.config.controller.heading_estimator.compass_time_constant_s == 1.5F);
  CHECK_FALSE(load.config.controller.navigator.network.inhibition.gripper_contexts);
  CHECK_FALSE(load.config.controller.navigator.network.inhibition.width_specific_couples);
  CHECK(load.config.control.rate_hz == 50.0);
  CHECK(load.config.control.teaching);
  CHECK(load.config.telemetry.enabled);
  CHECK(load.config.telemetry.domain_id == 42);
  CHECK(load.config.telemetry.cyclone_config == "/etc/leash/dds.xml");
}

TEST_CASE("A missing required key is named with the file and its section's line") {
  const std::string error = error_of("version: 1\ncan:\n  interface: vcan0\ncamera:\n  source: synthetic\n");
  CHECK(error == "robot.yaml:1: memory: missing required key");
  const std::string nested = error_of(R"(version: 1
can:
  io_node: 9
camera:
  source: synthetic
memory:
  file: m
)");
  CHECK(nested == "robot.yaml:2: can.interface: missing required key");
}

TEST_CASE("A value of the wrong type is named with its line and what was found") {
  const std::string error = error_of(std::string(kMinimal) + "control:\n  rate_hz: fast\n");
  CHECK(error == "robot.yaml:10: control.rate_hz: expected a number, found 'fast'");
  const std::string flag = error_of(std::string(kMinimal) + "telemetry:\n  enabled: yes\n");
  CHECK(flag == "robot.yaml:10: telemetry.enabled: expected true or false, found 'yes'");
  const std::string text = error_of(std::string(kMinimal) + "control:\n  realtime_priority: \"50\"\n");
  CHECK(text.find("robot.yaml:10: control.realtime_priority: expected an integer in 0..99") == 0);
}

TEST_CASE("An unknown key is named, with the keys that are known there") {
  const std::string error = error_of(std::string(kMinimal) + "controller:\n  cruise_speed: 0.2\n");
  CHECK(error.find("robot.yaml:10: controller.cruise_speed: unknown key; expected one of: cruise_speed_mps") == 0);
  const std::string top = error_of(std::string(kMinimal) + "camra:\n  source: v4l2\n");
  CHECK(top.find("robot.yaml:9: camra: unknown key") == 0);
}

TEST_CASE("A value out of range is named with the range") {
  CHECK(error_of(std::string(kMinimal) + "control:\n  rate_hz: 0.5\n") ==
        "robot.yaml:10: control.rate_hz: must be within 1..200, found 0.5");
  CHECK(error_of(std::string(kMinimal) + "memory2: 1\n").find("robot.yaml:9: memory2: unknown key") == 0);
  CHECK(error_of(R"(version: 1
can:
  interface: vcan0
  io_node: 64
camera:
  source: synthetic
memory:
  file: m
)") == "robot.yaml:4: can.io_node: 64 is outside 0..63");
  CHECK(error_of(R"(version: 1
can:
  interface: vcan0
  right_axis_node: 0
camera:
  source: synthetic
memory:
  file: m
)") == "robot.yaml:4: can.right_axis_node: the node ids must be distinct (left 0, right 0, io 8)");
  CHECK(error_of(std::string(kMinimal) + "controller:\n  stop_range_m: 0.8\n") ==
        "robot.yaml:10: controller.stop_range_m: must not exceed slow_down_range_m (0.6)");
}

TEST_CASE("The controller's model is a model description: the paper's as written, or a bad one named") {
  const ConfigLoad paper = parse_config(std::string(kMinimal) + "controller:\n  model: paper\n", "robot.yaml");
  REQUIRE(paper.ok());
  CHECK_FALSE(paper.config.controller.navigator.copy_known_places);
  CHECK(paper.config.controller.navigator.panorama_weight == 1.0F);
  CHECK(error_of(std::string(kMinimal) + "controller:\n  model: paper+copies\n") ==
        "robot.yaml:10: controller.model: model 'paper+copies': no switch named 'copies'");
}

TEST_CASE("A camera key of the other source, a wrong version and bad YAML are refused") {
  CHECK(error_of("version: 1\ncan:\n  interface: x\ncamera:\n  source: v4l2\n  device: /dev/video0\n  frame_file: f\n"
                 "memory:\n  file: m\n") == "robot.yaml:7: camera.frame_file: only for source shared_frame");
  CHECK(error_of("version: 2\n") == "robot.yaml:1: version: this runtime reads version 1");
  CHECK(error_of("version: 1\ncan: [\n").find("robot.yaml:") == 0);
  CHECK(error_of("").find("robot.yaml: the file holds no YAML document") == 0);
}

TEST_CASE("The log level is info by default, set by log.level, and a bad level is named with its line") {
  CHECK(load_config(LEASH_DEFAULT_CONFIG).config.log.level == LogLevel::info);
  const ConfigLoad absent = parse_config(kMinimal, "robot.yaml");
  REQUIRE(absent.ok());
  CHECK(absent.config.log.level == LogLevel::info);
  const ConfigLoad debug = parse_config(std::string(kMinimal) + "log:\n  level: debug\n", "robot.yaml");
  INFO(debug.error);
  REQUIRE(debug.ok());
  CHECK(debug.config.log.level == LogLevel::debug);
  CHECK(error_of(std::string(kMinimal) + "log:\n  level: loud\n") ==
        "robot.yaml:10: log.level: expected error, warning, notice, info or debug, found 'loud'");
  CHECK(error_of(std::string(kMinimal) + "log:\n  level: 3\n") ==
        "robot.yaml:10: log.level: expected error, warning, notice, info or debug, found '3'");
  CHECK(error_of(std::string(kMinimal) + "log:\n  levels: info\n").find("robot.yaml:10: log.levels: unknown key") == 0);
}

TEST_CASE("With in-memory devices the can section may be left out") {
  const ConfigLoad load =
      parse_config("version: 1\ndevices: in_memory\ncamera:\n  source: synthetic\nmemory:\n  file: m\n", "r.yaml");
  INFO(load.error);
  REQUIRE(load.ok());
  CHECK(load.config.devices == DeviceBackend::in_memory);
  CHECK(error_of("version: 1\ndevices: ram\n") == "robot.yaml:2: devices: expected can or in_memory, found 'ram'");
}

TEST_CASE("A host gamepad through evdev is configured, and its keys belong to evdev only") {
  const ConfigLoad load = parse_config(std::string(kMinimal) + R"(joystick:
  source: evdev
  device: /dev/input/event3
  turn_axis_code: 3
  invert_turn: false
  button_codes: [304, 305, 308]
  reopen_after_s: 2.5
)",
                                       "robot.yaml");
  INFO(load.error);
  REQUIRE(load.ok());
  CHECK(load.config.joystick.source == JoystickSource::evdev);
  CHECK(load.config.joystick.device == "/dev/input/event3");
  const hal::EvdevMapping& mapping = load.config.joystick.evdev.mapping;
  CHECK(mapping.axes[JoystickState::kTurnAxis].code == 3);
  CHECK_FALSE(mapping.axes[JoystickState::kTurnAxis].inverted);
  CHECK(mapping.axes[1].code == ABS_Y);  // the axes and buttons the config does not name keep the decoder's keys
  CHECK(mapping.buttons == std::array<std::uint16_t, 8>{304, 305, 308, BTN_WEST, BTN_TL, BTN_TR, BTN_SELECT, BTN_START});
  CHECK(load.config.joystick.evdev.reopen_after_s == 2.5);
  CHECK_FALSE(load.config.joystick.evdev.accept_streams);  // the robot takes a real input device only
  CHECK(parse_config(kMinimal, "robot.yaml").config.joystick.source == JoystickSource::can);
  CHECK(error_of(std::string(kMinimal) + "joystick:\n  source: can\n  device: /dev/input/event3\n") ==
        "robot.yaml:11: joystick.device: only for source evdev");
  CHECK(error_of(std::string(kMinimal) + "joystick:\n  source: evdev\n  device: d\n  button_codes: [304]\n") ==
        "robot.yaml:12: joystick.button_codes: expected 3 key codes (buttons 0, 1, 2: close small, close big, open), "
        "found 1");
  CHECK(error_of(std::string(kMinimal) + "joystick:\n  source: can\n  reopen_after_s: 1\n") ==
        "robot.yaml:11: joystick.reopen_after_s: only for source evdev");
  CHECK(error_of(std::string(kMinimal) + "joystick:\n  source: evdev\n  device: d\n  reopen_after_s: 0\n") ==
        "robot.yaml:12: joystick.reopen_after_s: must be within 0.05..60, found 0");
  CHECK(error_of(std::string(kMinimal) + "joystick:\n  source: evdev\n") ==
        "robot.yaml:9: joystick.device: missing required key");
}

TEST_CASE("Remote teaching is configured with its credentials and a domain of its own") {
  const ConfigLoad load = parse_config(std::string(kMinimal) + R"(joystick:
  source: remote
  credentials: /etc/leash/credentials
  domain_id: 8
  cyclone_config: /etc/leash/cyclonedds.xml
telemetry:
  enabled: true
  domain_id: 7
)",
                                       "robot.yaml");
  INFO(load.error);
  REQUIRE(load.ok());
  CHECK(load.config.joystick.source == JoystickSource::remote);
  CHECK(load.config.joystick.remote.credentials_dir == "/etc/leash/credentials");
  CHECK(load.config.joystick.remote.domain_id == 8);
  CHECK(load.config.joystick.remote.cyclone_config == "/etc/leash/cyclonedds.xml");
  CHECK(std::string(to_string(load.config.joystick.source)) == "remote");

  const std::string remote = std::string(kMinimal) + "joystick:\n  source: remote\n";
  CHECK(error_of(remote + "  domain_id: 8\n") == "robot.yaml:9: joystick.credentials: missing required key");
  CHECK(error_of(remote + "  credentials: c\n") == "robot.yaml:9: joystick.domain_id: missing required key");
  CHECK(error_of(remote + "  credentials: c\n  domain_id: 231\n") ==
        "robot.yaml:12: joystick.domain_id: 231 is outside 0..230");
  CHECK(error_of(remote + "  credentials: c\n  domain_id: 7\ntelemetry:\n  enabled: true\n  domain_id: 7\n") ==
        "robot.yaml:12: joystick.domain_id: must differ from telemetry.domain_id (7): remote teaching needs a domain "
        "of its own");
  // Telemetry off: its domain id is not in use.
  CHECK(parse_config(remote + "  credentials: c\n  domain_id: 7\ntelemetry:\n  enabled: false\n  domain_id: 7\n",
                     "robot.yaml")
            .ok());
  CHECK(error_of(remote + "  credentials: c\n  domain_id: 8\n  device: /dev/input/event3\n") ==
        "robot.yaml:13: joystick.device: only for source evdev");
  CHECK(error_of(std::string(kMinimal) + "joystick:\n  source: evdev\n  device: d\n  domain_id: 8\n") ==
        "robot.yaml:12: joystick.domain_id: only for source remote");
  CHECK(error_of(std::string(kMinimal) + "joystick:\n  source: can\n  credentials: c\n") ==
        "robot.yaml:11: joystick.credentials: only for source remote");
  CHECK(error_of(std::string(kMinimal) + "joystick:\n  source: dds\n") ==
        "robot.yaml:10: joystick.source: expected can, evdev or remote, found 'dds'");
}

TEST_CASE("A missing config file is an error naming it") {
  const ConfigLoad load = load_config("/nonexistent/leash/robot.yaml");
  REQUIRE_FALSE(load.ok());
  CHECK(load.error.find("/nonexistent/leash/robot.yaml") != std::string::npos);
}
