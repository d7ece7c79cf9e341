// The C++ side of the cantools cross-check (test_can_dbc_crosscheck.py, test_can_odrive_reference.py): it turns JSON
// signal values into frames with the codec and frames back into JSON values, so Python can compare every message
// with what cantools makes of docs/can/leash.dbc. Test tool only; nodes are the default CanNodeIds.
//
//   can_codec_frames layout             every message's layout as the codec has it (one JSON array)
//   can_codec_frames encode < requests  {"frame_id": 13, "signals": {"Input_Vel": 1.5, ...}} a line ->
//                                       {"frame_id": 13, "error": "none", "dlc": 8, "data": [0, 0, 192, 63, ...]}
//   can_codec_frames decode < frames    {"frame_id": 13, "dlc": 8, "data": [...]} a line ->
//                                       {"frame_id": 13, "error": "none", "signals": {...}}

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include <CLI/CLI.hpp>

#include "tests/support/can_messages.hpp"

namespace {

using nlohmann::json;
namespace can = leash::hal::can;
namespace odrive = leash::hal::can::odrive;
namespace io_node = leash::hal::can::io_node;

/// One DBC signal of a message struct, read and written as a number.
template <typename Message>
struct Field {
  std::string name;
  std::function<double(const Message&)> get;
  std::function<void(Message&, double)> set;
};

template <typename Value>
double to_number(Value value) {
  if constexpr (std::is_enum_v<Value>) {
    return static_cast<double>(static_cast<std::underlying_type_t<Value>>(value));
  } else {
    return static_cast<double>(value);
  }
}

template <typename Value>
struct IntegerOf {
  using type = Value;
};
template <typename Value>
  requires std::is_enum_v<Value>
struct IntegerOf<Value> {
  using type = std::underlying_type_t<Value>;
};

/// A JSON number as a field's type; one the type cannot hold exactly is the tool's caller's mistake.
template <typename Value>
Value from_number(double number, const std::string& name) {
  if constexpr (std::is_floating_point_v<Value>) {
    return static_cast<Value>(number);
  } else {
    using Integer = typename IntegerOf<Value>::type;
    if (std::trunc(number) != number || number < static_cast<double>(std::numeric_limits<Integer>::min()) ||
        number > static_cast<double>(std::numeric_limits<Integer>::max())) {
      throw std::runtime_error("value " + std::to_string(number) + " does not fit field " + name);
    }
    return static_cast<Value>(static_cast<Integer>(number));
  }
}

template <typename Message, typename Value>
Field<Message> member(std::string name, Value Message::*pointer) {
  const std::string label = name;
  return {std::move(name), [pointer](const Message& message) { return to_number(message.*pointer); },
          [pointer, label](Message& message, double number) { message.*pointer = from_number<Value>(number, label); }};
}

Field<io_node::Joystick> joystick_axis(std::string name, std::size_t index) {
  return {std::move(name), [index](const io_node::Joystick& message) { return to_number(message.axes[index]); },
          [index](io_node::Joystick& message, double number) { message.axes[index] = static_cast<float>(number); }};
}

template <typename Message>
std::vector<Field<Message>> fields();

template <>
std::vector<Field<odrive::Heartbeat>> fields<odrive::Heartbeat>() {
  return {member("Axis_Error", &odrive::Heartbeat::axis_error), member("Axis_State", &odrive::Heartbeat::axis_state)};
}
template <>
std::vector<Field<odrive::Estop>> fields<odrive::Estop>() { return {}; }
template <>
std::vector<Field<odrive::SetAxisState>> fields<odrive::SetAxisState>() {
  return {member("Axis_Requested_State", &odrive::SetAxisState::requested_state)};
}
template <>
std::vector<Field<odrive::EncoderEstimates>> fields<odrive::EncoderEstimates>() {
  return {member("Pos_Estimate", &odrive::EncoderEstimates::pos_estimate_rev),
          member("Vel_Estimate", &odrive::EncoderEstimates::vel_estimate_revps)};
}
template <>
std::vector<Field<odrive::SetControllerMode>> fields<odrive::SetControllerMode>() {
  return {member("Control_Mode", &odrive::SetControllerMode::control_mode),
          member("Input_Mode", &odrive::SetControllerMode::input_mode)};
}
template <>
std::vector<Field<odrive::SetInputVel>> fields<odrive::SetInputVel>() {
  return {member("Input_Vel", &odrive::SetInputVel::input_vel_revps),
          member("Input_Torque_FF", &odrive::SetInputVel::input_torque_ff_nm)};
}
template <>
std::vector<Field<odrive::ClearErrors>> fields<odrive::ClearErrors>() { return {}; }
template <>
std::vector<Field<io_node::Heartbeat>> fields<io_node::Heartbeat>() {
  return {member("uptime_ms", &io_node::Heartbeat::uptime_ms), member("node_state", &io_node::Heartbeat::node_state),
          member("protocol_version", &io_node::Heartbeat::protocol_version),
          member("counter", &io_node::Heartbeat::counter)};
}
template <>
std::vector<Field<io_node::PanCommand>> fields<io_node::PanCommand>() {
  return {member("target_angle_rad", &io_node::PanCommand::target_angle_rad),
          member("speed_limit_radps", &io_node::PanCommand::speed_limit_radps),
          member("counter", &io_node::PanCommand::counter)};
}
template <>
std::vector<Field<io_node::GripperCommand>> fields<io_node::GripperCommand>() {
  return {member("motion", &io_node::GripperCommand::motion),
          member("target_width_m", &io_node::GripperCommand::target_width_m),
          member("counter", &io_node::GripperCommand::counter)};
}
template <>
std::vector<Field<io_node::PanStatus>> fields<io_node::PanStatus>() {
  return {member("angle_rad", &io_node::PanStatus::angle_rad), member("moving", &io_node::PanStatus::moving),
          member("status", &io_node::PanStatus::status), member("counter", &io_node::PanStatus::counter)};
}
template <>
std::vector<Field<io_node::Compass>> fields<io_node::Compass>() {
  return {member("heading_rad", &io_node::Compass::heading_rad), member("status", &io_node::Compass::status),
          member("counter", &io_node::Compass::counter)};
}
template <>
std::vector<Field<io_node::Ultrasonic>> fields<io_node::Ultrasonic>() {
  return {member("range_m", &io_node::Ultrasonic::range_m), member("status", &io_node::Ultrasonic::status),
          member("counter", &io_node::Ultrasonic::counter)};
}
template <>
std::vector<Field<io_node::GripperStatus>> fields<io_node::GripperStatus>() {
  return {member("width_m", &io_node::GripperStatus::width_m),
          member("width_state", &io_node::GripperStatus::width_state),
          member("status", &io_node::GripperStatus::status), member("counter", &io_node::GripperStatus::counter)};
}
template <>
std::vector<Field<io_node::Joystick>> fields<io_node::Joystick>() {
  return {joystick_axis("axis_0", 0), joystick_axis("axis_1", 1), joystick_axis("axis_2", 2),
          joystick_axis("axis_3", 3), member("buttons", &io_node::Joystick::buttons),
          member("status", &io_node::Joystick::status), member("connected", &io_node::Joystick::connected),
          member("counter", &io_node::Joystick::counter)};
}

/// One message at one node: what the three commands need of it.
struct Entry {
  std::string dbc_name;
  const can::MessageLayout* layout = nullptr;
  std::function<json(const json& signals)> encode;
  std::function<json(const can::CanFrame& frame)> decode;
};

template <typename Message>
void add(std::map<std::uint32_t, Entry>& entries, std::uint8_t node, const std::string& prefix) {
  const std::vector<Field<Message>> message_fields = fields<Message>();
  std::set<std::string> names;
  for (const Field<Message>& field : message_fields) names.insert(field.name);
  std::set<std::string> layout_names;
  for (const can::SignalLayout& signal : Message::kLayout.signals) layout_names.emplace(signal.name);
  if (names != layout_names) {
    throw std::logic_error("the tool's fields differ from the layout of " + std::string(Message::kLayout.name));
  }

  Entry entry;
  entry.dbc_name = prefix + std::string(Message::kLayout.name);
  entry.layout = &Message::kLayout;
  entry.encode = [message_fields, node](const json& signals) {
    if (signals.size() != message_fields.size()) throw std::runtime_error("expected every signal: " + signals.dump());
    Message message;
    for (const Field<Message>& field : message_fields) {
      field.set(message, signals.at(field.name).template get<double>());
    }
    const can::Encoded encoded = encode(node, message);
    json data = json::array();
    for (std::size_t i = 0; i < encoded.frame.dlc; ++i) data.push_back(encoded.frame.data[i]);
    return json{{"error", can::to_string(encoded.error)}, {"dlc", encoded.frame.dlc}, {"data", data}};
  };
  entry.decode = [message_fields, node](const can::CanFrame& frame) {
    const can::Decoded<Message> decoded = leash::test::decode<Message>(node, frame);
    json result{{"error", can::to_string(decoded.error)}};
    if (decoded.ok()) {
      json signals = json::object();
      for (const Field<Message>& field : message_fields) signals[field.name] = field.get(decoded.message);
      result["signals"] = signals;
    }
    return result;
  };
  entries.emplace(can::frame_id(node, Message::kLayout.message_id), std::move(entry));
}

template <typename... Messages>
void add_all(std::map<std::uint32_t, Entry>& entries, std::uint8_t node, const std::string& prefix,
             std::tuple<Messages...>* /*list*/) {
  (add<Messages>(entries, node, prefix), ...);
}

std::map<std::uint32_t, Entry> all_entries() {
  const can::CanNodeIds ids;
  std::map<std::uint32_t, Entry> entries;
  add_all(entries, ids.left_axis, "LeftAxis_", static_cast<leash::test::OdriveMessages*>(nullptr));
  add_all(entries, ids.right_axis, "RightAxis_", static_cast<leash::test::OdriveMessages*>(nullptr));
  add_all(entries, ids.io_node, "", static_cast<leash::test::IoNodeMessages*>(nullptr));
  return entries;
}

const char* type_name(can::SignalType type) {
  switch (type) {
    case can::SignalType::unsigned_integer: return "unsigned";
    case can::SignalType::signed_integer: return "signed";
    case can::SignalType::float32: return "float32";
  }
  return "unknown";
}

json layouts(const std::map<std::uint32_t, Entry>& entries) {
  json messages = json::array();
  for (const auto& [id, entry] : entries) {
    json signals = json::array();
    for (const can::SignalLayout& signal : entry.layout->signals) {
      signals.push_back({{"name", signal.name}, {"start_bit", signal.start_bit}, {"length_bits", signal.length_bits},
                         {"type", type_name(signal.type)}, {"factor", signal.factor}, {"offset", signal.offset},
                         {"raw_minimum", signal.raw_minimum}, {"raw_maximum", signal.raw_maximum}});
    }
    messages.push_back({{"frame_id", id}, {"name", entry.dbc_name}, {"dlc", entry.layout->dlc},
                        {"cycle_time_ms", entry.layout->cycle_time_ms}, {"signals", signals}});
  }
  return messages;
}

const Entry& entry_for(const std::map<std::uint32_t, Entry>& entries, const json& request) {
  const auto found = entries.find(request.at("frame_id").get<std::uint32_t>());
  if (found == entries.end()) throw std::runtime_error("no message with frame id " + request.at("frame_id").dump());
  return found->second;
}

can::CanFrame frame_of(const json& request) {
  can::CanFrame frame;
  frame.id = request.at("frame_id").get<std::uint32_t>();
  frame.dlc = request.at("dlc").get<std::uint8_t>();
  const json& data = request.at("data");
  if (data.size() > can::CanFrame::kMaxDataBytes) throw std::runtime_error("more than 8 data bytes");
  for (std::size_t i = 0; i < data.size(); ++i) frame.data[i] = data[i].get<std::uint8_t>();
  return frame;
}

}  // namespace

int main(int argc, char** argv) {
  std::string command;
  CLI::App app{"leash's CAN codec for the cantools cross-check: layout, or encode / decode JSON lines on stdin"};
  app.add_option("command", command, "layout | encode | decode")
      ->required()
      ->check(CLI::IsMember({"layout", "encode", "decode"}));
  CLI11_PARSE(app, argc, argv);
  try {
    const std::map<std::uint32_t, Entry> entries = all_entries();
    if (command == "layout") {
      std::cout << layouts(entries).dump() << '\n';
      return 0;
    }
    std::string line;
    while (std::getline(std::cin, line)) {
      if (line.empty()) continue;
      const json request = json::parse(line);
      const Entry& entry = entry_for(entries, request);
      json result = command == "encode" ? entry.encode(request.at("signals")) : entry.decode(frame_of(request));
      result["frame_id"] = request.at("frame_id");
      std::cout << result.dump() << '\n';
    }
    return 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "can_codec_frames: %s\n", error.what());
    return 2;
  }
}
