#pragma once
// A CAN frame's payload as the 64-bit word the codec packs (byte 0 lowest), and the bits a message's signals use:
// what a round trip must preserve, for the unit tests and the fuzz targets.

#include <cstddef>
#include <cstdint>

#include "hal/can/codec/can_frame.hpp"
#include "hal/can/codec/frame_packing.hpp"
#include "hal/can/codec/signal_layout.hpp"

namespace leash::test {

inline std::uint64_t used_bits(const hal::can::MessageLayout& layout) noexcept {
  std::uint64_t mask = 0;
  for (const hal::can::SignalLayout& signal : layout.signals) {
    mask |= hal::can::field_mask(signal.length_bits) << signal.start_bit;
  }
  return mask;
}

inline std::uint64_t bits_of(const hal::can::CanFrame& frame) noexcept {
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < hal::can::CanFrame::kMaxDataBytes; ++i) {
    bits |= static_cast<std::uint64_t>(frame.data[i]) << (8U * i);
  }
  return bits;
}

}  // namespace leash::test
