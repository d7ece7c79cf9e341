#include "host/runtime/runtime_config.hpp"

#include <exception>
#include <optional>
#include <string_view>
#include <vector>

#include "host/config/model_description_text.hpp"
#include "host/config/yaml_fields.hpp"
#include "host/memory_file/read_file.hpp"

namespace leash::runtime {
namespace {

using config::Field;
using config::FieldError;
using config::Mapping;
using config::number_text;
using config::reject;

constexpr std::int64_t kFormatVersion = 1;
/// A config file is a page of text; anything larger is the wrong path.
constexpr std::size_t kMaxConfigBytes = 1U << 20U;
/// joystick.button_codes names buttons 0, 1, 2, TeachingParameters' close small, close big and open; the
/// decoder's other buttons keep their default keys (the controller does not use them).
constexpr std::size_t kTeachingButtons = 3;
/// The domains make-credentials.sh's governance covers (the most Cyclone's access control takes).
constexpr std::int64_t kMaxSecureDomainId = 230;

/// A finite number within [low, high].
float read_within(const Field& field, float low, float high) {
  const float value = config::read_number(field);
  if (value < low || value > high) {
    reject(field, "must be within " + number_text(low) + ".." + number_text(high) + ", found " + number_text(value));
  }
  return value;
}

/// Sets `target` from `key` when the mapping has it; absent keys keep their default.
void optional_within(const Mapping& map, std::string_view key, float low, float high, float& target) {
  if (const std::optional<Field> field = map.optional(key)) target = read_within(*field, low, high);
}

void optional_within(const Mapping& map, std::string_view key, float low, float high, double& target) {
  if (const std::optional<Field> field = map.optional(key)) target = read_within(*field, low, high);
}

void optional_bool(const Mapping& map, std::string_view key, bool& target) {
  if (const std::optional<Field> field = map.optional(key)) target = config::read_bool(*field);
}

std::uint8_t read_node_id(const Field& field) {
  return static_cast<std::uint8_t>(config::read_integer(field, 0, hal::can::kMaxNodeId));
}

void read_can(const Field& field, RuntimeConfig& out) {
  const Mapping can(field, {"interface", "left_axis_node", "right_axis_node", "io_node"});
  out.can_interface = config::read_text(can.required("interface"));
  std::optional<Field> last_id;
  for (const auto& [key, id] : {std::pair<std::string_view, std::uint8_t*>{"left_axis_node", &out.node_ids.left_axis},
                                {"right_axis_node", &out.node_ids.right_axis},
                                {"io_node", &out.node_ids.io_node}}) {
    if (const std::optional<Field> value = can.optional(key)) {
      *id = read_node_id(*value);
      last_id = value;
    }
  }
  if (!hal::can::valid(out.node_ids)) {
    reject(last_id.value_or(field), "the node ids must be distinct (left " + std::to_string(out.node_ids.left_axis) +
                                        ", right " + std::to_string(out.node_ids.right_axis) + ", io " +
                                        std::to_string(out.node_ids.io_node) + ")");
  }
}

void read_camera(const Field& field, CameraConfig& out) {
  const Mapping camera(field, {"source", "device", "frame_file"});
  const Field source = camera.required("source");
  const std::string name = config::read_text(source);
  if (name == "v4l2") {
    out.source = CameraSource::v4l2;
    out.device = config::read_text(camera.required("device"));
    if (const auto unused = camera.optional("frame_file")) reject(*unused, "only for source shared_frame");
  } else if (name == "shared_frame") {
    out.source = CameraSource::shared_frame;
    out.frame_file = config::read_text(camera.required("frame_file"));
    if (const auto unused = camera.optional("device")) reject(*unused, "only for source v4l2");
  } else if (name == "synthetic") {
    out.source = CameraSource::synthetic;
    if (const auto unused = camera.optional("device")) reject(*unused, "only for source v4l2");
    if (const auto unused = camera.optional("frame_file")) reject(*unused, "only for source shared_frame");
  } else {
    reject(source, "expected v4l2, shared_frame or synthetic, found '" + name + "'");
  }
}

/// Which source each joystick key belongs to (all but `source`): a key of another source is refused.
struct JoystickKey {
  const char* key;
  JoystickSource source;
};
constexpr JoystickKey kJoystickKeys[] = {
    {"device", JoystickSource::evdev},         {"turn_axis_code", JoystickSource::evdev},
    {"invert_turn", JoystickSource::evdev},    {"button_codes", JoystickSource::evdev},
    {"reopen_after_s", JoystickSource::evdev}, {"credentials", JoystickSource::remote},
    {"domain_id", JoystickSource::remote},     {"cyclone_config", JoystickSource::remote},
};

JoystickSource read_joystick_source(const Field& source) {
  const std::string name = config::read_text(source);
  for (const JoystickSource known : {JoystickSource::can, JoystickSource::evdev, JoystickSource::remote}) {
    if (name == to_string(known)) return known;
  }
  reject(source, "expected can, evdev or remote, found '" + name + "'");
}

void read_evdev(const Mapping& joystick, JoystickConfig& out) {
  out.device = config::read_text(joystick.required("device"));
  hal::EvdevAxis& turn = out.evdev.mapping.axes[JoystickState::kTurnAxis];
  if (const auto code = joystick.optional("turn_axis_code")) {
    turn.code = static_cast<std::uint16_t>(config::read_integer(*code, 0, ABS_MAX));
  }
  optional_bool(joystick, "invert_turn", turn.inverted);
  if (const auto codes = joystick.optional("button_codes")) {
    const std::vector<Field> elements = config::read_sequence(*codes);
    if (elements.size() != kTeachingButtons) {
      reject(*codes, "expected 3 key codes (buttons 0, 1, 2: close small, close big, open), found " +
                         std::to_string(elements.size()));
    }
    for (std::size_t i = 0; i < elements.size(); ++i) {
      out.evdev.mapping.buttons[i] = static_cast<std::uint16_t>(config::read_integer(elements[i], 0, KEY_MAX));
    }
  }
  optional_within(joystick, "reopen_after_s", 0.05F, 60.0F, out.evdev.reopen_after_s);
}

void read_remote(const Mapping& joystick, const TelemetryConfig& telemetry, RemoteTeachingConfig& out) {
  out.credentials_dir = config::read_text(joystick.required("credentials"));
  const Field domain = joystick.required("domain_id");
  out.domain_id = static_cast<std::uint32_t>(config::read_integer(domain, 0, kMaxSecureDomainId));
  if (telemetry.enabled && out.domain_id == telemetry.domain_id) {
    reject(domain, "must differ from telemetry.domain_id (" + std::to_string(telemetry.domain_id) +
                       "): remote teaching needs a domain of its own");
  }
  if (const auto file = joystick.optional("cyclone_config")) out.cyclone_config = config::read_text(*file);
}

/// `telemetry` is read first: remote teaching's domain must differ from it.
void read_joystick(const Field& field, const TelemetryConfig& telemetry, JoystickConfig& out) {
  const Mapping joystick(field, {"source", "device", "turn_axis_code", "invert_turn", "button_codes", "reopen_after_s",
                                 "credentials", "domain_id", "cyclone_config"});
  out.source = read_joystick_source(joystick.required("source"));
  for (const JoystickKey& key : kJoystickKeys) {
    if (key.source == out.source) continue;
    if (const auto unused = joystick.optional(key.key)) {
      reject(*unused, std::string("only for source ") + to_string(key.source));
    }
  }
  if (out.source == JoystickSource::evdev) read_evdev(joystick, out);
  if (out.source == JoystickSource::remote) read_remote(joystick, telemetry, out.remote);
}

void read_control(const Field& field, ControlConfig& out) {
  const Mapping control(field, {"rate_hz", "realtime_priority", "lock_memory", "check_timeout_s", "stall_after_s",
                                "recover_after_s", "teaching"});
  optional_within(control, "rate_hz", 1.0F, 200.0F, out.rate_hz);
  if (const auto priority = control.optional("realtime_priority")) {
    out.realtime_priority = static_cast<int>(config::read_integer(*priority, 0, 99));
  }
  optional_bool(control, "lock_memory", out.lock_memory);
  optional_within(control, "check_timeout_s", 0.1F, 60.0F, out.check_timeout_s);
  optional_within(control, "stall_after_s", 0.02F, 5.0F, out.stall_after_s);
  if (out.stall_after_s <= 1.0 / out.rate_hz) {
    reject(control.optional("stall_after_s").value_or(field),
           "must be longer than one control period (" + number_text(static_cast<float>(1.0 / out.rate_hz)) + " s)");
  }
  optional_within(control, "recover_after_s", 0.0F, 10.0F, out.recover_after_s);
  optional_bool(control, "teaching", out.teaching);
}

void read_controller(const Field& field, ControllerParameters& out) {
  const Mapping controller(field, {"cruise_speed_mps", "turn_gain_radps", "max_turn_rate_radps", "full_rate_turn_around",
                                   "slow_down_range_m",
                                   "stop_range_m", "obstacle_range_m", "place_recruitment_floor", "panorama_weight", "steering_blend",
                                   "steering_window_rad", "heading_time_constant_s", "model", "joystick_dead_zone",
                                   "joystick_turn_rate_radps",
                                   "wheel_radius_m", "track_width_m", "max_wheel_speed_radps"});
  HeadingControlParameters& heading = out.navigator.heading;
  optional_within(controller, "cruise_speed_mps", 0.0F, 2.0F, heading.cruise_speed_mps);
  optional_within(controller, "turn_gain_radps", 0.0F, 20.0F, heading.turn_gain_radps);
  optional_within(controller, "max_turn_rate_radps", 0.0F, 10.0F, heading.max_turn_rate_radps);
  optional_bool(controller, "full_rate_turn_around", heading.full_rate_turn_around);
  optional_within(controller, "slow_down_range_m", 0.0F, 5.0F, heading.slow_down_range_m);
  optional_within(controller, "stop_range_m", 0.0F, 5.0F, heading.stop_range_m);
  if (heading.stop_range_m > heading.slow_down_range_m) {
    reject(controller.optional("stop_range_m").value_or(field), "must not exceed slow_down_range_m (" +
                                                                    number_text(heading.slow_down_range_m) + ")");
  }
  optional_within(controller, "obstacle_range_m", 0.0F, 5.0F, out.navigator.obstacle_range_m);
  optional_within(controller, "place_recruitment_floor", 0.0F, 1.0F, out.navigator.place_recruitment_floor);
  optional_within(controller, "panorama_weight", 0.05F, 1.0F, out.navigator.panorama_weight);
  optional_within(controller, "steering_blend", 0.0F, 1.0F, out.navigator.steering_blend);
  optional_within(controller, "steering_window_rad", 0.0F, kPi, out.navigator.steering_window_rad);
  optional_within(controller, "heading_time_constant_s", 0.0F, 10.0F, out.heading_estimator.compass_time_constant_s);
  optional_within(controller, "joystick_dead_zone", 0.0F, 0.9F, out.teaching.dead_zone);
  optional_within(controller, "joystick_turn_rate_radps", 0.0F, 10.0F, out.teaching.max_turn_rate_radps);
  optional_within(controller, "wheel_radius_m", 0.005F, 0.5F, out.drive.wheel_radius_m);
  optional_within(controller, "track_width_m", 0.05F, 2.0F, out.drive.track_width_m);
  optional_within(controller, "max_wheel_speed_radps", 0.1F, 200.0F, out.drive.max_wheel_speed_radps);
  // Last, so a switch turned off sets the paper's value over the key above that holds ours.
  if (const auto model = controller.optional("model")) {
    std::string error;
    const std::optional<ModelDescription> description = parse_model_description(config::read_text(*model), error);
    if (!description) reject(*model, error);
    apply_model_description(*description, out);
  }
}

void read_memory(const Field& field, MemoryConfig& out) {
  const Mapping memory(field, {"file", "autosave_period_s"});
  out.file = config::read_text(memory.required("file"));
  optional_within(memory, "autosave_period_s", 0.01F, 86400.0F, out.autosave_period_s);
}

void read_telemetry(const Field& field, TelemetryConfig& out) {
  const Mapping telemetry(field, {"enabled", "domain_id", "cyclone_config"});
  out.enabled = config::read_bool(telemetry.required("enabled"));
  if (const auto id = telemetry.optional("domain_id")) {
    out.domain_id = static_cast<std::uint32_t>(config::read_integer(*id, 0, 232));
  }
  if (const auto file = telemetry.optional("cyclone_config")) out.cyclone_config = config::read_text(*file);
}

void read_log(const Field& field, LogConfig& out) {
  const Mapping log(field, {"level"});
  const Field level = log.required("level");
  const std::string name = config::read_text(level);
  const std::optional<LogLevel> parsed = parse_log_level(name);
  if (!parsed) reject(level, "expected error, warning, notice, info or debug, found '" + name + "'");
  out.level = *parsed;
}

RuntimeConfig read_runtime_config(const YAML::Node& root, const std::string& path) {
  const Mapping top({root, "", config::line_of(root, 1)},
                    {"version", "devices", "can", "camera", "joystick", "control", "controller", "memory",
                     "telemetry", "log"});
  const Field version = top.required("version");
  if (config::read_integer(version, 0, 1000) != kFormatVersion) {
    reject(version, "this runtime reads version " + std::to_string(kFormatVersion));
  }
  RuntimeConfig out;
  out.path = path;
  if (const auto devices = top.optional("devices")) {
    const std::string name = config::read_text(*devices);
    if (name == "can") {
      out.devices = DeviceBackend::can;
    } else if (name == "in_memory") {
      out.devices = DeviceBackend::in_memory;
    } else {
      reject(*devices, "expected can or in_memory, found '" + name + "'");
    }
  }
  // The CAN section describes the robot's bus; with in-memory devices it may be left out.
  if (out.devices == DeviceBackend::can) {
    read_can(top.required("can"), out);
  } else if (const auto can = top.optional("can")) {
    read_can(*can, out);
  }
  read_camera(top.required("camera"), out.camera);
  if (const auto telemetry = top.optional("telemetry")) read_telemetry(*telemetry, out.telemetry);
  if (const auto joystick = top.optional("joystick")) read_joystick(*joystick, out.telemetry, out.joystick);
  if (const auto control = top.optional("control")) read_control(*control, out.control);
  if (const auto controller = top.optional("controller")) read_controller(*controller, out.controller);
  read_memory(top.required("memory"), out.memory);
  if (const auto log = top.optional("log")) read_log(*log, out.log);
  return out;
}

std::string located(const std::string& path, int line, const std::string& field, const std::string& message) {
  std::string text = path;
  if (line > 0) text += ":" + std::to_string(line);
  text += ": ";
  if (!field.empty()) text += field + ": ";
  return text + message;
}

}  // namespace

ConfigLoad parse_config(const std::string& yaml_text, const std::string& path) {
  ConfigLoad load;
  try {
    load.config = read_runtime_config(config::load_single_document(yaml_text), path);
  } catch (const FieldError& error) {
    load.error = located(path, error.line, error.field, error.message);
  } catch (const YAML::Exception& error) {
    load.error = located(path, error.mark.is_null() ? 0 : error.mark.line + 1, "", "YAML syntax: " + error.msg);
  } catch (const std::exception& error) {
    load.error = located(path, 0, "", error.what());
  }
  return load;
}

ConfigLoad load_config(const std::string& path) {
  const FileBytes file = read_file(path, kMaxConfigBytes);
  if (!file.status.ok()) return {{}, "config: " + file.status.message};
  return parse_config(std::string(file.bytes.begin(), file.bytes.end()), path);
}

const char* to_string(DeviceBackend backend) { return backend == DeviceBackend::can ? "can" : "in_memory"; }
const char* to_string(JoystickSource source) {
  switch (source) {
    case JoystickSource::can: return "can";
    case JoystickSource::evdev: return "evdev";
    case JoystickSource::remote: return "remote";
  }
  return "?";
}

const char* to_string(CameraSource source) {
  switch (source) {
    case CameraSource::v4l2: return "v4l2";
    case CameraSource::shared_frame: return "shared_frame";
    case CameraSource::synthetic: return "synthetic";
  }
  return "?";
}

}  // namespace leash::runtime
