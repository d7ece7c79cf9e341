#pragma once
// The packing every message shares, so each encoder and decoder is one call per signal. Signals are little-endian
// bit fields of the 64-bit word the eight data bytes make (byte 0 lowest), as the DBC lays them out. Raw values are
// rounded to nearest, ties to even, as cantools rounds, so both produce the same bytes.

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "hal/can/codec/can_frame.hpp"
#include "hal/can/codec/codec_result.hpp"
#include "hal/can/codec/node_ids.hpp"
#include "hal/can/codec/signal_layout.hpp"

namespace leash::hal::can {

constexpr std::uint64_t field_mask(std::uint8_t length_bits) noexcept {
  return length_bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << length_bits) - 1U;
}

/// Builds one frame of `message` signal by signal. The first bad value sets the error; once it is set, later
/// values are ignored and finish() returns it.
class FrameWriter {
 public:
  FrameWriter(std::uint8_t node_id, const MessageLayout& message) noexcept {
    if (node_id > kMaxNodeId) {
      error_ = CodecError::invalid_node_id;
      return;
    }
    frame_.id = frame_id(node_id, message.message_id);
    frame_.dlc = message.dlc;
  }

  /// An integer or enumerator signal, checked against the raw range.
  void put_integer(const SignalLayout& signal, std::int64_t raw) noexcept {
    if (raw < signal.raw_minimum || raw > signal.raw_maximum) return fail(CodecError::out_of_range);
    put_bits(signal, static_cast<std::uint64_t>(raw));
  }

  void put_flag(const SignalLayout& signal, bool value) noexcept { put_bits(signal, value ? 1U : 0U); }

  /// A physical value: scaled, rounded to the nearest raw step and checked against the raw range.
  void put_scaled(const SignalLayout& signal, float physical) noexcept {
    if (!std::isfinite(physical)) return fail(CodecError::not_finite);
    const double raw = std::nearbyint((static_cast<double>(physical) - signal.offset) / signal.factor);
    if (raw < static_cast<double>(signal.raw_minimum) || raw > static_cast<double>(signal.raw_maximum)) {
      return fail(CodecError::out_of_range);
    }
    put_bits(signal, static_cast<std::uint64_t>(static_cast<std::int64_t>(raw)));
  }

  void put_float32(const SignalLayout& signal, float value) noexcept {
    if (!std::isfinite(value)) return fail(CodecError::not_finite);
    put_bits(signal, std::bit_cast<std::uint32_t>(value));
  }

  Encoded finish() const noexcept {
    if (error_ != CodecError::none) return {CanFrame{}, error_};
    CanFrame frame = frame_;
    for (std::size_t i = 0; i < frame.dlc && i < CanFrame::kMaxDataBytes; ++i) {
      frame.data[i] = static_cast<std::uint8_t>(bits_ >> (8U * i));
    }
    return {frame, CodecError::none};
  }

 private:
  void fail(CodecError error) noexcept {
    if (error_ == CodecError::none) error_ = error;
  }
  void put_bits(const SignalLayout& signal, std::uint64_t raw) noexcept {
    bits_ |= (raw & field_mask(signal.length_bits)) << signal.start_bit;
  }

  CanFrame frame_;
  std::uint64_t bits_ = 0;
  CodecError error_ = CodecError::none;
};

/// Reads one frame as `message` of `node_id`: the constructor checks the node id, the frame id and the length, each
/// read checks its value. The first failure is kept; reads after it return harmless values that finish() discards.
class FrameReader {
 public:
  FrameReader(std::uint8_t node_id, const MessageLayout& message, const CanFrame& frame) noexcept {
    if (node_id > kMaxNodeId) {
      error_ = CodecError::invalid_node_id;
    } else if (frame.id != frame_id(node_id, message.message_id)) {
      error_ = CodecError::wrong_id;
    } else if (frame.dlc != message.dlc) {
      error_ = CodecError::wrong_length;
    } else {
      for (std::size_t i = 0; i < CanFrame::kMaxDataBytes; ++i) {
        bits_ |= static_cast<std::uint64_t>(frame.data[i]) << (8U * i);
      }
    }
  }

  /// An integer or enumerator signal; outside the raw range it is out_of_range and reads as the raw minimum.
  std::int64_t integer(const SignalLayout& signal) noexcept {
    const std::int64_t raw = raw_of(signal);
    if (raw < signal.raw_minimum || raw > signal.raw_maximum) {
      fail(CodecError::out_of_range);
      return signal.raw_minimum;
    }
    return raw;
  }

  bool flag(const SignalLayout& signal) noexcept { return raw_of(signal) != 0; }

  float scaled(const SignalLayout& signal) noexcept {
    return static_cast<float>(static_cast<double>(integer(signal)) * signal.factor + signal.offset);
  }

  float float32(const SignalLayout& signal) noexcept {
    const float value = std::bit_cast<float>(static_cast<std::uint32_t>(raw_of(signal)));
    if (!std::isfinite(value)) fail(CodecError::not_finite);
    return value;
  }

  template <typename Message>
  Decoded<Message> finish(const Message& message) const noexcept {
    if (error_ != CodecError::none) return {Message{}, error_};
    return {message, CodecError::none};
  }

 private:
  void fail(CodecError error) noexcept {
    if (error_ == CodecError::none) error_ = error;
  }
  std::int64_t raw_of(const SignalLayout& signal) const noexcept {
    const std::uint64_t mask = field_mask(signal.length_bits);
    const std::uint64_t field = (bits_ >> signal.start_bit) & mask;
    const bool negative = signal.type == SignalType::signed_integer && signal.length_bits > 0 &&
                          ((field >> (signal.length_bits - 1U)) & 1U) != 0U;
    return static_cast<std::int64_t>(negative ? (field | ~mask) : field);
  }

  std::uint64_t bits_ = 0;
  CodecError error_ = CodecError::none;
};

}  // namespace leash::hal::can
