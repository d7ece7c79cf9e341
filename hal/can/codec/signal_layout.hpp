#pragma once
// Signals and messages as docs/can/leash.dbc declares them. Each message's layout constants are written to be read
// side by side with its BO_ block; tests/unit/can checks every field of them against the DBC with cantools.

#include <cstdint>
#include <span>
#include <string_view>

namespace leash::hal::can {

enum class SignalType : std::uint8_t {
  unsigned_integer,
  signed_integer,  ///< two's complement over length_bits
  float32,         ///< IEEE single precision (the DBC's SIG_VALTYPE_ 1); factor, offset and raw range unused
};

/// One SG_ line. Every leash signal is little-endian (Intel, @1).
struct SignalLayout {
  std::string_view name;  ///< as in the DBC
  std::uint8_t start_bit = 0;  ///< the least significant bit; bit 0 is bit 0 of data[0]
  std::uint8_t length_bits = 0;
  SignalType type = SignalType::unsigned_integer;
  double factor = 1.0;  ///< physical = raw * factor + offset
  double offset = 0.0;
  /// The DBC's [minimum|maximum] in raw units. A signal the DBC leaves unbounded ([0|0], as ODrive's does) spans
  /// its whole field here.
  std::int64_t raw_minimum = 0;
  std::int64_t raw_maximum = 0;
};

/// One BO_ block, for a node of the default CanNodeIds.
struct MessageLayout {
  std::string_view name;  ///< as in the DBC, without the LeftAxis_ / RightAxis_ prefix of an ODrive message
  std::uint8_t message_id = 0;  ///< the low five bits of the frame id
  std::uint8_t dlc = 0;
  /// GenMsgCycleTime: how often the sender sends it; 0 for a frame sent on events. Receivers derive staleness
  /// timeouts from it.
  std::uint16_t cycle_time_ms = 0;
  std::span<const SignalLayout> signals;
};

}  // namespace leash::hal::can
