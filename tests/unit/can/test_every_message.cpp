// Properties every message of both protocols keeps: a round trip returns the message, any other frame id or length
// is refused, and any payload at all decodes either to a message that re-encodes to the same bits or to an error.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <random>

#include "hal/can/codec/frame_packing.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/support/can_frame_bits.hpp"
#include "tests/support/can_messages.hpp"

using namespace leash::hal::can;
using leash::test::bits_of;
using leash::test::decode;
using leash::test::sample;
using leash::test::used_bits;

namespace {

/// Both axes for an ODrive message; the default and the highest node id for the IO node.
template <typename Message>
std::array<std::uint8_t, 2> nodes() {
  if constexpr (leash::test::kIsOdrive<Message>) {
    return {0, 1};
  } else {
    return {8, 63};
  }
}

}  // namespace

#define LEASH_ALL_CAN_MESSAGES                                                                                    \
  odrive::Heartbeat, odrive::Estop, odrive::SetAxisState, odrive::EncoderEstimates, odrive::SetControllerMode,    \
      odrive::SetInputVel, odrive::ClearErrors, io_node::Heartbeat, io_node::PanCommand, io_node::GripperCommand, \
      io_node::PanStatus, io_node::Compass, io_node::Ultrasonic, io_node::GripperStatus, io_node::Joystick

TEMPLATE_TEST_CASE("Every message: a round trip returns the message at its id and length", "", LEASH_ALL_CAN_MESSAGES) {
  const MessageLayout& layout = TestType::kLayout;
  for (const std::uint8_t node : nodes<TestType>()) {
    const Encoded encoded = encode(node, sample<TestType>());
    REQUIRE(encoded.ok());
    CHECK(encoded.frame.id == frame_id(node, layout.message_id));
    CHECK(encoded.frame.dlc == layout.dlc);
    const Decoded<TestType> decoded = decode<TestType>(node, encoded.frame);
    REQUIRE(decoded.ok());
    CHECK(decoded.message == sample<TestType>());
  }
}

TEMPLATE_TEST_CASE("Every message: another node, another message id or another length is refused", "",
                   LEASH_ALL_CAN_MESSAGES) {
  const MessageLayout& layout = TestType::kLayout;
  for (const std::uint8_t node : nodes<TestType>()) {
    const CanFrame good = encode(node, sample<TestType>()).frame;
    for (std::uint8_t other_node = 0; other_node <= kMaxNodeId; ++other_node) {
      if (other_node == node) continue;
      CanFrame moved = good;
      moved.id = frame_id(other_node, layout.message_id);
      CHECK(decode<TestType>(node, moved).error == CodecError::wrong_id);
    }
    for (std::uint8_t other_message = 0; other_message <= kMessageIdMask; ++other_message) {
      if (other_message == layout.message_id) continue;
      CanFrame moved = good;
      moved.id = frame_id(node, other_message);
      CHECK(decode<TestType>(node, moved).error == CodecError::wrong_id);
    }
    for (std::uint8_t dlc = 0; dlc <= 15; ++dlc) {
      if (dlc == layout.dlc) continue;
      CanFrame resized = good;
      resized.dlc = dlc;
      CHECK(decode<TestType>(node, resized).error == CodecError::wrong_length);
    }
  }
  CHECK(encode(kMaxNodeId + 1, sample<TestType>()).error == CodecError::invalid_node_id);
  CHECK(decode<TestType>(kMaxNodeId + 1, CanFrame{}).error == CodecError::invalid_node_id);
  CHECK(decode<TestType>(255, CanFrame{}).error == CodecError::invalid_node_id);
}

TEMPLATE_TEST_CASE("Every message: any payload decodes to an error or to a message that re-encodes to its bits", "",
                   LEASH_ALL_CAN_MESSAGES) {
  const MessageLayout& layout = TestType::kLayout;
  const std::uint8_t node = nodes<TestType>()[0];
  const std::uint64_t mask = used_bits(layout);
  std::mt19937_64 random(0x1ea5U + layout.message_id);
  int accepted = 0;
  int refused = 0;
  constexpr int kFrames = 20000;
  for (int i = 0; i < kFrames; ++i) {
    // Half the payloads are random bits; the other half put each signal near its range (two raw steps either side,
    // within its field), so every message sees valid and out-of-range values, whatever the odds of random bits.
    std::uint64_t bits = random();
    if (i % 2 == 1) {
      for (const SignalLayout& signal : layout.signals) {
        if (signal.type == SignalType::float32) continue;
        const bool is_signed = signal.type == SignalType::signed_integer;
        const std::int64_t field_low = is_signed ? -(std::int64_t{1} << (signal.length_bits - 1)) : 0;
        const std::int64_t field_high = static_cast<std::int64_t>(field_mask(signal.length_bits)) + field_low;
        std::uniform_int_distribution<std::int64_t> near(std::max(field_low, signal.raw_minimum - 2),
                                                         std::min(field_high, signal.raw_maximum + 2));
        const std::uint64_t field = field_mask(signal.length_bits) << signal.start_bit;
        bits = (bits & ~field) | ((static_cast<std::uint64_t>(near(random)) << signal.start_bit) & field);
      }
    }
    CanFrame frame{frame_id(node, layout.message_id), layout.dlc, {}};
    for (std::size_t b = 0; b < CanFrame::kMaxDataBytes; ++b) {
      frame.data[b] = static_cast<std::uint8_t>(bits >> (8U * b));
    }
    const Decoded<TestType> decoded = decode<TestType>(node, frame);
    if (!decoded.ok()) {
      ++refused;
      CHECK((decoded.error == CodecError::out_of_range || decoded.error == CodecError::not_finite));
      continue;
    }
    ++accepted;
    const Encoded again = encode(node, decoded.message);
    REQUIRE(again.ok());
    CHECK((bits_of(again.frame) & mask) == (bits & mask));
  }
  CHECK(accepted > kFrames / 20);
  INFO("refused " << refused);
}

TEMPLATE_TEST_CASE("Every message: encoding and decoding allocate nothing, good input or bad", "",
                   LEASH_ALL_CAN_MESSAGES) {
  const std::uint8_t node = nodes<TestType>()[0];
  const TestType message = sample<TestType>();
  const CanFrame good = encode(node, message).frame;
  CanFrame garbage{good.id, good.dlc, {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}};
  std::size_t refused = 0;
  leash::test::start_counting_allocations();
  for (int i = 0; i < 1000; ++i) {
    refused += encode(node, message).ok() ? 0U : 1U;
    refused += decode<TestType>(node, good).ok() ? 0U : 1U;
    refused += decode<TestType>(node, garbage).ok() ? 0U : 1U;
    refused += decode<TestType>(node + 1U, good).ok() ? 0U : 1U;
  }
  const std::size_t allocations = leash::test::stop_counting_allocations();
  CHECK(allocations == 0);
  CHECK(refused >= 1000);  // at least the other node's id, every time
}
