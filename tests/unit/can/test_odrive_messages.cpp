// ODrive CAN Simple messages (hal/can/codec/odrive_messages.hpp): the bytes a real ODrive sends and expects, for the
// left and right axes, and every bad input rejected.
#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <limits>

#include "hal/can/codec/odrive_messages.hpp"

using namespace leash::hal::can;
using namespace leash::hal::can::odrive;

namespace {

using Bytes = std::array<std::uint8_t, 8>;

constexpr std::uint8_t kLeft = 0;
constexpr std::uint8_t kRight = 1;

CanFrame frame(std::uint32_t id, std::uint8_t dlc, Bytes data = {}) { return CanFrame{id, dlc, data}; }

}  // namespace

TEST_CASE("ODrive: Set_Input_Vel is two little-endian IEEE floats at id node << 5 | 0x0D") {
  const Encoded left = encode(kLeft, SetInputVel{.input_vel_revps = 1.5F, .input_torque_ff_nm = 0.0F});
  REQUIRE(left.ok());
  CHECK(left.frame.id == 0x00D);
  CHECK(left.frame.dlc == 8);
  CHECK(left.frame.data == Bytes{0x00, 0x00, 0xC0, 0x3F, 0x00, 0x00, 0x00, 0x00});

  const Encoded right = encode(kRight, SetInputVel{.input_vel_revps = -2.25F, .input_torque_ff_nm = 0.5F});
  REQUIRE(right.ok());
  CHECK(right.frame.id == 0x02D);
  CHECK(right.frame.data == Bytes{0x00, 0x00, 0x10, 0xC0, 0x00, 0x00, 0x00, 0x3F});

  const auto decoded = decode<SetInputVel>(kRight, right.frame);
  REQUIRE(decoded.ok());
  CHECK(decoded.message.input_vel_revps == -2.25F);
  CHECK(decoded.message.input_torque_ff_nm == 0.5F);
}

TEST_CASE("ODrive: Set_Axis_State and Set_Controller_Mode carry 32-bit enumerators") {
  const Encoded state = encode(kRight, SetAxisState{.requested_state = AxisState::closed_loop_control});
  REQUIRE(state.ok());
  CHECK(state.frame.id == 0x027);
  CHECK(state.frame.data == Bytes{0x08, 0, 0, 0, 0, 0, 0, 0});
  CHECK(decode<SetAxisState>(kRight, state.frame).message.requested_state == AxisState::closed_loop_control);

  const Encoded mode = encode(kLeft, SetControllerMode{.control_mode = ControlMode::velocity_control,
                                                      .input_mode = InputMode::vel_ramp});
  REQUIRE(mode.ok());
  CHECK(mode.frame.id == 0x00B);
  CHECK(mode.frame.data == Bytes{0x02, 0, 0, 0, 0x02, 0, 0, 0});
  const auto decoded = decode<SetControllerMode>(kLeft, mode.frame);
  REQUIRE(decoded.ok());
  CHECK(decoded.message.control_mode == ControlMode::velocity_control);
  CHECK(decoded.message.input_mode == InputMode::vel_ramp);
}

TEST_CASE("ODrive: a heartbeat reads the error word and the 32-bit state as ODrive's DBC does") {
  const auto motor_failed = decode<Heartbeat>(kLeft, frame(0x001, 8, {0x40, 0, 0, 0, 0x01, 0, 0, 0}));
  REQUIRE(motor_failed.ok());
  CHECK(motor_failed.message.axis_error == 0x40);
  CHECK(motor_failed.message.axis_state == 1);
  CHECK(motor_failed.message.current_state() == AxisState::idle);

  // Firmware 0.5.2 and later: state in byte 4, "trajectory done" in bit 7 of byte 7.
  const auto flags = decode<Heartbeat>(kRight, frame(0x021, 8, {0, 0, 0, 0, 0x08, 0, 0, 0x80}));
  REQUIRE(flags.ok());
  CHECK(flags.message.axis_error == 0);
  CHECK(flags.message.axis_state == 0x80000008U);
  CHECK(flags.message.current_state() == AxisState::closed_loop_control);
}

TEST_CASE("ODrive: encoder estimates read back as the floats sent") {
  const Encoded encoded = encode(kRight, EncoderEstimates{.pos_estimate_rev = 10.0F, .vel_estimate_revps = -0.75F});
  REQUIRE(encoded.ok());
  CHECK(encoded.frame.id == 0x029);
  CHECK(encoded.frame.data == Bytes{0x00, 0x00, 0x20, 0x41, 0x00, 0x00, 0x40, 0xBF});
  const auto decoded = decode<EncoderEstimates>(kRight, encoded.frame);
  REQUIRE(decoded.ok());
  CHECK(decoded.message.pos_estimate_rev == 10.0F);
  CHECK(decoded.message.vel_estimate_revps == -0.75F);
}

TEST_CASE("ODrive: Estop and Clear_Errors are empty frames") {
  const Encoded estop = encode(kLeft, Estop{});
  REQUIRE(estop.ok());
  CHECK(estop.frame.id == 0x002);
  CHECK(estop.frame.dlc == 0);
  CHECK(estop.frame.data == Bytes{});
  CHECK(decode<Estop>(kLeft, estop.frame).ok());

  const Encoded clear = encode(kRight, ClearErrors{});
  REQUIRE(clear.ok());
  CHECK(clear.frame.id == 0x038);
  CHECK(clear.frame.dlc == 0);
  CHECK(decode<ClearErrors>(kRight, clear.frame).ok());
  CHECK(decode<ClearErrors>(kRight, frame(0x038, 1)).error == CodecError::wrong_length);
}

TEST_CASE("ODrive: node ids are parameters, up to 63") {
  const Encoded node_63 = encode(63, SetInputVel{.input_vel_revps = 1.0F});
  REQUIRE(node_63.ok());
  CHECK(node_63.frame.id == 0x7ED);
  CHECK(decode<SetInputVel>(63, node_63.frame).ok());
  CHECK(encode(64, SetInputVel{}).error == CodecError::invalid_node_id);
  CHECK(decode<SetInputVel>(64, node_63.frame).error == CodecError::invalid_node_id);
}

TEST_CASE("ODrive: a frame of the other axis or of another message is wrong_id") {
  const Encoded left = encode(kLeft, SetInputVel{.input_vel_revps = 1.0F});
  CHECK(decode<SetInputVel>(kRight, left.frame).error == CodecError::wrong_id);
  CHECK(decode<EncoderEstimates>(kLeft, left.frame).error == CodecError::wrong_id);
  CHECK(decode<Heartbeat>(kLeft, frame(0x009, 8)).error == CodecError::wrong_id);
}

TEST_CASE("ODrive: a frame of the wrong length is wrong_length") {
  for (const std::uint8_t dlc : {0, 4, 7, 9, 15}) {
    CHECK(decode<Heartbeat>(kLeft, frame(0x001, dlc)).error == CodecError::wrong_length);
    CHECK(decode<EncoderEstimates>(kLeft, frame(0x009, dlc)).error == CodecError::wrong_length);
  }
  CHECK(decode<Estop>(kLeft, frame(0x002, 8)).error == CodecError::wrong_length);
}

TEST_CASE("ODrive: NaN or infinite floats are not_finite, sent or received") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  CHECK(encode(kLeft, SetInputVel{.input_vel_revps = nan}).error == CodecError::not_finite);
  CHECK(encode(kLeft, SetInputVel{.input_vel_revps = 1.0F, .input_torque_ff_nm = -inf}).error ==
        CodecError::not_finite);
  CHECK(encode(kLeft, EncoderEstimates{.pos_estimate_rev = inf}).error == CodecError::not_finite);

  const CanFrame nan_position = frame(0x009, 8, {0x00, 0x00, 0xC0, 0x7F, 0x00, 0x00, 0x00, 0x00});
  CHECK(decode<EncoderEstimates>(kLeft, nan_position).error == CodecError::not_finite);
  const CanFrame inf_velocity = frame(0x009, 8, {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x7F});
  CHECK(decode<EncoderEstimates>(kLeft, inf_velocity).error == CodecError::not_finite);
}

TEST_CASE("ODrive: enumerators ODrive does not define are out_of_range, sent or received") {
  CHECK(encode(kLeft, SetAxisState{.requested_state = static_cast<AxisState>(14)}).error == CodecError::out_of_range);
  CHECK(encode(kLeft, SetControllerMode{.control_mode = static_cast<ControlMode>(4)}).error ==
        CodecError::out_of_range);
  CHECK(encode(kLeft, SetControllerMode{.input_mode = static_cast<InputMode>(9)}).error == CodecError::out_of_range);

  CHECK(decode<SetAxisState>(kLeft, frame(0x007, 8, {14, 0, 0, 0, 0, 0, 0, 0})).error == CodecError::out_of_range);
  CHECK(decode<SetAxisState>(kLeft, frame(0x007, 8, {8, 0, 0, 1, 0, 0, 0, 0})).error == CodecError::out_of_range);
  CHECK(decode<SetControllerMode>(kLeft, frame(0x00B, 8, {2, 0, 0, 0, 9, 0, 0, 0})).error ==
        CodecError::out_of_range);
  CHECK(decode<SetControllerMode>(kLeft, frame(0x00B, 8, {2, 0, 0, 0, 1, 0, 0, 0})).ok());
}

TEST_CASE("ODrive: every 32-bit heartbeat word is valid") {
  const Encoded encoded = encode(kRight, Heartbeat{.axis_error = 0xFFFFFFFF, .axis_state = 0xFFFFFFFF});
  REQUIRE(encoded.ok());
  CHECK(encoded.frame.data == Bytes{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF});
  const auto decoded = decode<Heartbeat>(kRight, encoded.frame);
  REQUIRE(decoded.ok());
  CHECK(decoded.message.axis_error == 0xFFFFFFFFU);
  CHECK(decoded.message.axis_state == 0xFFFFFFFFU);
}
