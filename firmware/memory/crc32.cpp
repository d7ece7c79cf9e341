#include "firmware/memory/crc32.hpp"

#include <array>
#include <cstddef>

namespace leash {

namespace {

constexpr std::uint32_t kReflectedPolynomial = 0xEDB88320U;
constexpr std::uint32_t kInitialValue = 0xFFFFFFFFU;
constexpr std::uint32_t kFinalXor = 0xFFFFFFFFU;

/// The CRC of every byte value, so that the loop below consumes a byte per step instead of a bit.
constexpr std::array<std::uint32_t, 256> make_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::size_t byte = 0; byte < table.size(); ++byte) {
    auto crc = static_cast<std::uint32_t>(byte);
    for (int bit = 0; bit < 8; ++bit) crc = (crc & 1U) != 0U ? (crc >> 1U) ^ kReflectedPolynomial : crc >> 1U;
    table[byte] = crc;
  }
  return table;
}

constexpr std::array<std::uint32_t, 256> kTable = make_table();
static_assert(kTable[1] == 0x77073096U && kTable[255] == 0x2D02EF8DU, "not the IEEE 802.3 table");

}  // namespace

std::uint32_t crc32(std::span<const std::uint8_t> bytes) {
  std::uint32_t crc = kInitialValue;
  for (const std::uint8_t byte : bytes) crc = kTable[(crc ^ byte) & 0xFFU] ^ (crc >> 8U);
  return crc ^ kFinalXor;
}

}  // namespace leash
