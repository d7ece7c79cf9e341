#pragma once
// One classic CAN frame as the codec sees it. The SocketCAN transport converts it to and from struct can_frame, so
// the codec itself needs no OS header and runs anywhere (tests, fuzzers, the simulator's bridge).

#include <array>
#include <cstddef>
#include <cstdint>

namespace leash::hal::can {

struct CanFrame {
  static constexpr std::size_t kMaxDataBytes = 8;

  std::uint32_t id = 0;  ///< 11-bit standard identifier, (node_id << 5) | message id
  std::uint8_t dlc = 0;  ///< data bytes in use; a decoder rejects any dlc but its message's
  /// Encoders leave the bytes past dlc zero; decoders ignore them, and bits no signal uses.
  std::array<std::uint8_t, kMaxDataBytes> data{};
};

}  // namespace leash::hal::can
