#pragma once
// encode() and decode() for every message of both protocols, from one list per message. Each message struct
// names its signals once, in frame order, in a member template
//
//   template <typename Fields> void fields(Fields& fields) noexcept {
//     fields.scaled(signals::kRange, range_m);   // a scaled integer (factor, offset and range from the DBC)
//     fields.integer(signals::kStatus, status);  // an integer or an enumerator, range-checked
//     fields.integer(signals::kCounter, counter);
//   }
//
// which FieldWriter walks to build a frame and FieldReader to read one, so an encoder and its decoder cannot
// disagree on a signal. Fields::kWriting lets a message adjust a value on the way out (the compass's full turn).

#include <concepts>
#include <cstdint>

#include "hal/can/codec/frame_packing.hpp"

namespace leash::hal::can {

/// The frame side of encode(): each call puts one signal.
class FieldWriter {
 public:
  static constexpr bool kWriting = true;

  explicit FieldWriter(FrameWriter& writer) noexcept : writer_(writer) {}

  template <typename Integer>
  void integer(const SignalLayout& signal, const Integer& value) noexcept {
    writer_.put_integer(signal, static_cast<std::int64_t>(value));
  }
  void flag(const SignalLayout& signal, const bool& value) noexcept { writer_.put_flag(signal, value); }
  void scaled(const SignalLayout& signal, const float& value) noexcept { writer_.put_scaled(signal, value); }
  void float32(const SignalLayout& signal, const float& value) noexcept { writer_.put_float32(signal, value); }

 private:
  FrameWriter& writer_;
};

/// The frame side of decode(): each call reads one signal into the message.
class FieldReader {
 public:
  static constexpr bool kWriting = false;

  explicit FieldReader(FrameReader& reader) noexcept : reader_(reader) {}

  template <typename Integer>
  void integer(const SignalLayout& signal, Integer& value) noexcept {
    value = static_cast<Integer>(reader_.integer(signal));
  }
  void flag(const SignalLayout& signal, bool& value) noexcept { value = reader_.flag(signal); }
  void scaled(const SignalLayout& signal, float& value) noexcept { value = reader_.scaled(signal); }
  void float32(const SignalLayout& signal, float& value) noexcept { value = reader_.float32(signal); }

 private:
  FrameReader& reader_;
};

/// A message of either protocol: its layout, and its signals for both directions.
template <typename Message>
concept WireMessage = requires(Message message, FieldWriter& writer, FieldReader& reader) {
  { Message::kLayout } -> std::convertible_to<const MessageLayout&>;
  message.fields(writer);
  message.fields(reader);
};

/// The frame of `message` for the node with `node_id`. Errors: invalid_node_id, not_finite (NaN or infinity),
/// out_of_range (a value outside its signal's range, or no enumerator of its type).
template <WireMessage Message>
Encoded encode(std::uint8_t node_id, Message message) noexcept {
  FrameWriter writer(node_id, Message::kLayout);
  FieldWriter fields(writer);
  message.fields(fields);
  return writer.finish();
}

/// `frame` read as `Message` of the node with `node_id`. Errors: invalid_node_id, wrong_id, wrong_length,
/// not_finite (a NaN or infinite float), out_of_range (a raw value outside its signal's range, or no enumerator
/// of its type).
template <WireMessage Message>
Decoded<Message> decode(std::uint8_t node_id, const CanFrame& frame) noexcept {
  FrameReader reader(node_id, Message::kLayout, frame);
  FieldReader fields(reader);
  Message message;
  message.fields(fields);
  return reader.finish(message);
}

}  // namespace leash::hal::can
