#pragma once
// How a CAN decoder's fuzz target reads its input bytes: the node id the decoder is asked for, the frame id, the dlc
// and the eight data bytes, as they could arrive from a bus or a broken driver. Nothing is clamped: node ids above
// 63, ids with the extended, remote or error flags of struct can_frame, and dlc above 8 all reach the decoder.
//
//   offset  size  field
//        0     1  node id given to decode<Message>()
//        1     4  CanFrame::id, little-endian
//        5     1  CanFrame::dlc
//        6     8  CanFrame::data
//
// A shorter input reads as if zero-padded; bytes past 14 are ignored. The seed corpus writes frames the same way.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/can/codec/can_frame.hpp"

namespace leash::fuzz {

struct FrameInput {
  std::uint8_t node_id = 0;
  hal::can::CanFrame frame;
};

inline constexpr std::size_t kFrameInputBytes = 1 + 4 + 1 + hal::can::CanFrame::kMaxDataBytes;

inline FrameInput read_frame_input(std::span<const std::uint8_t> bytes) noexcept {
  std::array<std::uint8_t, kFrameInputBytes> padded{};
  for (std::size_t i = 0; i < padded.size() && i < bytes.size(); ++i) padded[i] = bytes[i];
  FrameInput input;
  input.node_id = padded[0];
  for (std::size_t i = 0; i < 4; ++i) input.frame.id |= static_cast<std::uint32_t>(padded[1 + i]) << (8U * i);
  input.frame.dlc = padded[5];
  for (std::size_t i = 0; i < hal::can::CanFrame::kMaxDataBytes; ++i) input.frame.data[i] = padded[6 + i];
  return input;
}

inline std::array<std::uint8_t, kFrameInputBytes> write_frame_input(const FrameInput& input) noexcept {
  std::array<std::uint8_t, kFrameInputBytes> bytes{};
  bytes[0] = input.node_id;
  for (std::size_t i = 0; i < 4; ++i) bytes[1 + i] = static_cast<std::uint8_t>(input.frame.id >> (8U * i));
  bytes[5] = input.frame.dlc;
  for (std::size_t i = 0; i < hal::can::CanFrame::kMaxDataBytes; ++i) bytes[6 + i] = input.frame.data[i];
  return bytes;
}

}  // namespace leash::fuzz
