#pragma once
// The property every CAN decoder's fuzz target checks on each input (fuzz_frame_input.hpp says how bytes become a
// frame). The decoder must refuse a frame for the reason the frame itself gives: invalid_node_id, then wrong_id,
// then wrong_length, in that order, and otherwise out_of_range or not_finite, always with a default message. A frame
// it accepts must survive a round trip: encode() takes the message, gives back the same id, dlc and signal bits
// (the bits no signal uses and the bytes past dlc are free), and decoding that frame gives the same message.
// A violation aborts, so libFuzzer records the input as a crash.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>

#include "hal/can/codec/codec_result.hpp"
#include "hal/can/codec/node_ids.hpp"
#include "tests/fuzz/fuzz_frame_input.hpp"
#include "tests/support/can_frame_bits.hpp"
#include "tests/support/can_messages.hpp"

namespace leash::fuzz {

inline void require(bool holds, const hal::can::MessageLayout& layout, const char* what) {
  if (holds) return;
  std::fprintf(stderr, "fuzz %.*s: %s\n", static_cast<int>(layout.name.size()), layout.name.data(), what);
  std::abort();
}

/// Why the frame is not `layout`'s message of `node_id`, judged from the frame alone; none when it is.
inline hal::can::CodecError addressing_error(const FrameInput& input, const hal::can::MessageLayout& layout) {
  using hal::can::CodecError;
  if (input.node_id > hal::can::kMaxNodeId) return CodecError::invalid_node_id;
  if (input.frame.id != hal::can::frame_id(input.node_id, layout.message_id)) return CodecError::wrong_id;
  if (input.frame.dlc != layout.dlc) return CodecError::wrong_length;
  return CodecError::none;
}

template <typename Message>
void check_decoder(std::span<const std::uint8_t> bytes) {
  using hal::can::CodecError;
  const hal::can::MessageLayout& layout = Message::kLayout;
  const FrameInput input = read_frame_input(bytes);
  const hal::can::Decoded<Message> decoded = test::decode<Message>(input.node_id, input.frame);

  const CodecError addressing = addressing_error(input, layout);
  if (addressing != CodecError::none || !decoded.ok()) {
    require(decoded.message == Message{}, layout, "a refused frame decoded to a message other than the default");
    if (addressing != CodecError::none) {
      require(decoded.error == addressing, layout, "refused for another reason than its node id, id or dlc");
    } else {
      require(decoded.error == CodecError::out_of_range || decoded.error == CodecError::not_finite, layout,
              "a well-addressed frame refused for a reason other than its values");
    }
    return;
  }

  const hal::can::Encoded again = encode(input.node_id, decoded.message);
  require(again.ok(), layout, "a decoded message does not encode");
  require(again.frame.id == input.frame.id && again.frame.dlc == input.frame.dlc, layout,
          "re-encoding changed the id or the dlc");
  const std::uint64_t signal_bits = test::used_bits(layout);
  require((test::bits_of(again.frame) & signal_bits) == (test::bits_of(input.frame) & signal_bits), layout,
          "re-encoding changed a signal's bits");
  for (std::size_t i = again.frame.dlc; i < hal::can::CanFrame::kMaxDataBytes; ++i) {
    require(again.frame.data[i] == 0, layout, "the encoder left a byte past dlc non-zero");
  }
  const hal::can::Decoded<Message> twice = test::decode<Message>(input.node_id, again.frame);
  require(twice.ok() && twice.message == decoded.message, layout, "the re-encoded frame decodes to another message");
}

}  // namespace leash::fuzz
