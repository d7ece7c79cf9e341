// The IO node's messages (hal/can/codec/io_node_messages.hpp): bytes worked out by hand from docs/can/leash.dbc,
// the ends of every range, and every bad input rejected.
#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <limits>

#include "hal/can/codec/io_node_messages.hpp"

using namespace leash::hal::can;
using namespace leash::hal::can::io_node;

namespace {

using Bytes = std::array<std::uint8_t, 8>;

constexpr std::uint8_t kNode = 8;

CanFrame frame(std::uint32_t id, Bytes data, std::uint8_t dlc = 8) { return CanFrame{id, dlc, data}; }

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

}  // namespace

TEST_CASE("IO node: the heartbeat carries uptime, state, protocol version and counter") {
  const Encoded encoded = encode(kNode, Heartbeat{.uptime_ms = 123456789, .node_state = NodeState::operational,
                                                  .protocol_version = kProtocolVersion, .counter = 0x10});
  REQUIRE(encoded.ok());
  CHECK(encoded.frame.id == 0x101);
  CHECK(encoded.frame.dlc == 8);
  CHECK(encoded.frame.data == Bytes{0x15, 0xCD, 0x5B, 0x07, 0x01, 0x01, 0x00, 0x10});
  const auto decoded = decode<Heartbeat>(kNode, encoded.frame);
  REQUIRE(decoded.ok());
  CHECK(decoded.message.uptime_ms == 123456789U);
  CHECK(decoded.message.node_state == NodeState::operational);
  CHECK(decoded.message.protocol_version == 1);
  CHECK(decoded.message.counter == 0x10);

  CHECK(decode<Heartbeat>(kNode, frame(0x101, {0, 0, 0, 0, 0x04, 1, 0, 0})).error == CodecError::out_of_range);
  CHECK(encode(kNode, Heartbeat{.node_state = static_cast<NodeState>(4)}).error == CodecError::out_of_range);
}

TEST_CASE("IO node: a pan command is a signed angle in 0.0001 rad and a speed in 0.001 rad/s") {
  const Encoded encoded =
      encode(kNode, PanCommand{.target_angle_rad = -0.5236F, .speed_limit_radps = 6.0F, .counter = 200});
  REQUIRE(encoded.ok());
  CHECK(encoded.frame.id == 0x102);
  CHECK(encoded.frame.data == Bytes{0x8C, 0xEB, 0x70, 0x17, 0, 0, 0, 0xC8});  // -5236, 6000
  const auto decoded = decode<PanCommand>(kNode, encoded.frame);
  REQUIRE(decoded.ok());
  CHECK(decoded.message.target_angle_rad == Approx(-0.5236F).margin(1e-6));
  CHECK(decoded.message.speed_limit_radps == Approx(6.0F).margin(1e-6));
  CHECK(decoded.message.counter == 200);
}

TEST_CASE("IO node: pan angles span -pi to pi to the step and no further") {
  CHECK(encode(kNode, PanCommand{.target_angle_rad = -3.1416F, .speed_limit_radps = 1.0F}).ok());
  CHECK(encode(kNode, PanCommand{.target_angle_rad = 3.1416F, .speed_limit_radps = 1.0F}).ok());
  CHECK(encode(kNode, PanCommand{.target_angle_rad = 3.1418F, .speed_limit_radps = 1.0F}).error ==
        CodecError::out_of_range);
  CHECK(encode(kNode, PanStatus{.angle_rad = -3.1418F}).error == CodecError::out_of_range);
  // raw 31417 received
  CHECK(decode<PanStatus>(kNode, frame(0x104, {0xB9, 0x7A, 0, 0, 0, 0, 0, 0})).error == CodecError::out_of_range);
  // raw -31416 received
  const auto lowest = decode<PanStatus>(kNode, frame(0x104, {0x48, 0x85, 0, 0, 0, 0, 0, 0}));
  REQUIRE(lowest.ok());
  CHECK(lowest.message.angle_rad == Approx(-3.1416).margin(1e-6));
}

TEST_CASE("IO node: a pan speed must be positive and at most 20 rad/s") {
  CHECK(encode(kNode, PanCommand{.speed_limit_radps = 0.0F}).error == CodecError::out_of_range);
  CHECK(encode(kNode, PanCommand{.speed_limit_radps = -1.0F}).error == CodecError::out_of_range);
  CHECK(encode(kNode, PanCommand{.speed_limit_radps = 0.001F}).ok());
  CHECK(encode(kNode, PanCommand{.speed_limit_radps = 20.0F}).ok());
  CHECK(encode(kNode, PanCommand{.speed_limit_radps = 20.01F}).error == CodecError::out_of_range);
  CHECK(encode(kNode, PanCommand{.target_angle_rad = kNan, .speed_limit_radps = 1.0F}).error == CodecError::not_finite);
  CHECK(encode(kNode, PanCommand{.speed_limit_radps = kInf}).error == CodecError::not_finite);
  CHECK(decode<PanCommand>(kNode, frame(0x102, {0, 0, 0, 0, 0, 0, 0, 0})).error == CodecError::out_of_range);
}

TEST_CASE("IO node: a gripper command is a motion and a width in 0.1 mm") {
  const Encoded encoded =
      encode(kNode, GripperCommand{.motion = GripperMotion::close, .target_width_m = 0.03F, .counter = 1});
  REQUIRE(encoded.ok());
  CHECK(encoded.frame.id == 0x103);
  CHECK(encoded.frame.data == Bytes{0x01, 0x2C, 0x01, 0, 0, 0, 0, 0x01});  // width raw 300
  const auto decoded = decode<GripperCommand>(kNode, encoded.frame);
  REQUIRE(decoded.ok());
  CHECK(decoded.message.motion == GripperMotion::close);
  CHECK(decoded.message.target_width_m == Approx(0.03F).margin(1e-7));

  CHECK(encode(kNode, GripperCommand{.target_width_m = 0.25F}).ok());
  CHECK(encode(kNode, GripperCommand{.target_width_m = 0.2501F}).error == CodecError::out_of_range);
  CHECK(encode(kNode, GripperCommand{.target_width_m = -0.001F}).error == CodecError::out_of_range);
  CHECK(encode(kNode, GripperCommand{.target_width_m = kNan}).error == CodecError::not_finite);
  CHECK(encode(kNode, GripperCommand{.motion = static_cast<GripperMotion>(2)}).error == CodecError::out_of_range);
  CHECK(decode<GripperCommand>(kNode, frame(0x103, {0x02, 0, 0, 0, 0, 0, 0, 0})).error == CodecError::out_of_range);
}

TEST_CASE("IO node: pan status carries angle, moving, status and counter") {
  const Encoded encoded =
      encode(kNode, PanStatus{.angle_rad = 2.618F, .moving = true, .status = DeviceStatus::ok, .counter = 255});
  REQUIRE(encoded.ok());
  CHECK(encoded.frame.id == 0x104);
  CHECK(encoded.frame.data == Bytes{0x44, 0x66, 0x01, 0, 0, 0, 0x00, 0xFF});  // 26180
  const auto decoded = decode<PanStatus>(kNode, encoded.frame);
  REQUIRE(decoded.ok());
  CHECK(decoded.message.angle_rad == Approx(2.618F).margin(1e-6));
  CHECK(decoded.message.moving);
  CHECK(decoded.message.status == DeviceStatus::ok);
  CHECK(decoded.message.counter == 255);
}

TEST_CASE("IO node: a compass heading covers 0 to 2 pi, and just below 2 pi is sent as 0") {
  const Encoded encoded = encode(kNode, Compass{.heading_rad = 1.5708F, .status = DeviceStatus::ok, .counter = 7});
  REQUIRE(encoded.ok());
  CHECK(encoded.frame.id == 0x105);
  CHECK(encoded.frame.data == Bytes{0x5C, 0x3D, 0, 0, 0, 0, 0x00, 0x07});  // 15708

  const Encoded top = encode(kNode, Compass{.heading_rad = 6.2831F});
  REQUIRE(top.ok());
  CHECK(decode<Compass>(kNode, top.frame).message.heading_rad == Approx(6.2831).margin(1e-6));

  for (const float full_turn : {6.28316F, 6.2831855F}) {
    const Encoded wrapped = encode(kNode, Compass{.heading_rad = full_turn, .status = DeviceStatus::ok});
    REQUIRE(wrapped.ok());
    CHECK(wrapped.frame.data[0] == 0);
    CHECK(wrapped.frame.data[1] == 0);
  }
  CHECK(encode(kNode, Compass{.heading_rad = 6.2832F}).error == CodecError::out_of_range);  // beyond 2 pi
  CHECK(encode(kNode, Compass{.heading_rad = 6.3F}).error == CodecError::out_of_range);
  CHECK(encode(kNode, Compass{.heading_rad = -0.001F}).error == CodecError::out_of_range);
  CHECK(encode(kNode, Compass{.heading_rad = kNan}).error == CodecError::not_finite);
  // raw 62832 received: 2 pi is no heading
  CHECK(decode<Compass>(kNode, frame(0x105, {0x70, 0xF5, 0, 0, 0, 0, 0, 0})).error == CodecError::out_of_range);
}

TEST_CASE("IO node: ultrasonic range in mm up to 10 m, with the device status") {
  const Encoded encoded =
      encode(kNode, Ultrasonic{.range_m = 4.0F, .status = DeviceStatus::out_of_range, .counter = 3});
  REQUIRE(encoded.ok());
  CHECK(encoded.frame.id == 0x106);
  CHECK(encoded.frame.data == Bytes{0xA0, 0x0F, 0, 0, 0, 0, 0x02, 0x03});  // 4000
  const auto decoded = decode<Ultrasonic>(kNode, encoded.frame);
  REQUIRE(decoded.ok());
  CHECK(decoded.message.range_m == Approx(4.0F).margin(1e-6));
  CHECK(decoded.message.status == DeviceStatus::out_of_range);

  CHECK(encode(kNode, Ultrasonic{.range_m = 0.0F}).ok());
  CHECK(encode(kNode, Ultrasonic{.range_m = 10.0F}).ok());
  CHECK(encode(kNode, Ultrasonic{.range_m = 10.001F}).error == CodecError::out_of_range);
  CHECK(encode(kNode, Ultrasonic{.range_m = -0.002F}).error == CodecError::out_of_range);
  CHECK(encode(kNode, Ultrasonic{.range_m = -kInf}).error == CodecError::not_finite);
  CHECK(decode<Ultrasonic>(kNode, frame(0x106, {0x11, 0x27, 0, 0, 0, 0, 0, 0})).error == CodecError::out_of_range);
}

TEST_CASE("IO node: gripper status carries width, what the jaws hold, status and counter") {
  const Encoded encoded = encode(kNode, GripperStatus{.width_m = 0.06F, .width_state = GripperWidthState::big,
                                                      .status = DeviceStatus::fault, .counter = 9});
  REQUIRE(encoded.ok());
  CHECK(encoded.frame.id == 0x107);
  CHECK(encoded.frame.data == Bytes{0x58, 0x02, 0x02, 0, 0, 0, 0x03, 0x09});  // 600
  const auto decoded = decode<GripperStatus>(kNode, encoded.frame);
  REQUIRE(decoded.ok());
  CHECK(decoded.message.width_m == Approx(0.06F).margin(1e-7));
  CHECK(decoded.message.width_state == GripperWidthState::big);
  CHECK(decoded.message.status == DeviceStatus::fault);

  CHECK(encode(kNode, GripperStatus{.width_state = static_cast<GripperWidthState>(3)}).error ==
        CodecError::out_of_range);
  CHECK(decode<GripperStatus>(kNode, frame(0x107, {0, 0, 0x03, 0, 0, 0, 0, 0})).error == CodecError::out_of_range);
  CHECK(encode(kNode, GripperStatus{.width_m = 0.3F}).error == CodecError::out_of_range);
}

TEST_CASE("IO node: the joystick carries four axes in 0.01, 16 buttons, connected, status and counter") {
  const Encoded encoded = encode(kNode, Joystick{.axes = {1.0F, -1.0F, 0.15F, -0.5F}, .buttons = 0b101,
                                                 .connected = true, .status = DeviceStatus::ok, .counter = 42});
  REQUIRE(encoded.ok());
  CHECK(encoded.frame.id == 0x108);
  CHECK(encoded.frame.data == Bytes{0x64, 0x9C, 0x0F, 0xCE, 0x05, 0x00, 0x10, 0x2A});
  const auto decoded = decode<Joystick>(kNode, encoded.frame);
  REQUIRE(decoded.ok());
  CHECK(decoded.message.axes[0] == Approx(1.0F).margin(1e-6));
  CHECK(decoded.message.axes[1] == Approx(-1.0F).margin(1e-6));
  CHECK(decoded.message.axes[2] == Approx(0.15F).margin(1e-6));
  CHECK(decoded.message.axes[3] == Approx(-0.5F).margin(1e-6));
  CHECK(decoded.message.buttons == 0b101);
  CHECK(decoded.message.connected);
  CHECK(decoded.message.status == DeviceStatus::ok);
  CHECK(decoded.message.counter == 42);
}

TEST_CASE("IO node: a joystick axis beyond -1 or 1 is out_of_range, sent or received") {
  CHECK(encode(kNode, Joystick{.axes = {1.02F, 0, 0, 0}}).error == CodecError::out_of_range);
  CHECK(encode(kNode, Joystick{.axes = {0, 0, 0, -1.02F}}).error == CodecError::out_of_range);
  CHECK(encode(kNode, Joystick{.axes = {0, kNan, 0, 0}}).error == CodecError::not_finite);
  CHECK(decode<Joystick>(kNode, frame(0x108, {0x65, 0, 0, 0, 0, 0, 0, 0})).error == CodecError::out_of_range);   // 101
  CHECK(decode<Joystick>(kNode, frame(0x108, {0, 0, 0, 0x80, 0, 0, 0, 0})).error == CodecError::out_of_range);   // -128
}

TEST_CASE("IO node: a device status outside ok, no_data, out_of_range, fault is out_of_range") {
  CHECK(encode(kNode, Compass{.status = static_cast<DeviceStatus>(4)}).error == CodecError::out_of_range);
  CHECK(encode(kNode, Joystick{.status = static_cast<DeviceStatus>(15)}).error == CodecError::out_of_range);
  for (const std::uint32_t id : {0x104U, 0x105U, 0x106U, 0x107U, 0x108U}) {
    CHECK(decode<Compass>(kNode, frame(id, {0, 0, 0, 0, 0, 0, 0x04, 0})).error ==
          (id == 0x105U ? CodecError::out_of_range : CodecError::wrong_id));
  }
  CHECK(decode<PanStatus>(kNode, frame(0x104, {0, 0, 0, 0, 0, 0, 0x0F, 0})).error == CodecError::out_of_range);
  CHECK(decode<Joystick>(kNode, frame(0x108, {0, 0, 0, 0, 0, 0, 0x05, 0})).error == CodecError::out_of_range);
  // the status nibble's neighbour bits belong to no signal in the compass frame and are ignored
  CHECK(decode<Compass>(kNode, frame(0x105, {0, 0, 0, 0, 0, 0, 0xF3, 0})).message.status == DeviceStatus::fault);
}

TEST_CASE("IO node: the node id is a parameter") {
  const Encoded node_20 = encode(20, Ultrasonic{.range_m = 1.0F, .status = DeviceStatus::ok});
  REQUIRE(node_20.ok());
  CHECK(node_20.frame.id == 0x286);
  CHECK(decode<Ultrasonic>(20, node_20.frame).ok());
  CHECK(decode<Ultrasonic>(kNode, node_20.frame).error == CodecError::wrong_id);
  CHECK(encode(64, Ultrasonic{.range_m = 1.0F}).error == CodecError::invalid_node_id);
}

TEST_CASE("IO node: every frame is 8 bytes, any other length is wrong_length") {
  for (const std::uint8_t dlc : {0, 1, 7, 9, 15}) {
    CHECK(decode<Heartbeat>(kNode, frame(0x101, {}, dlc)).error == CodecError::wrong_length);
    CHECK(decode<Joystick>(kNode, frame(0x108, {}, dlc)).error == CodecError::wrong_length);
  }
}
