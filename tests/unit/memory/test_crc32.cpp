// CRC-32 (IEEE 802.3): the check values every implementation (zlib, PNG, Ethernet) agrees on.
#include <catch2/catch.hpp>

#include <cstdint>
#include <span>
#include <string_view>

#include "firmware/memory/crc32.hpp"

using namespace leash;

namespace {
std::uint32_t crc_of(std::string_view text) {
  return crc32(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}
}  // namespace

TEST_CASE("CRC-32 gives the standard check values") {
  CHECK(crc_of("123456789") == 0xCBF43926U);
  CHECK(crc_of("") == 0x00000000U);
  CHECK(crc_of("The quick brown fox jumps over the lazy dog") == 0x414FA339U);
}
