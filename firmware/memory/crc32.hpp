#pragma once
// CRC-32 as in IEEE 802.3, zlib and PNG (reflected, polynomial 0xEDB88320, init and final xor 0xFFFFFFFF; the
// check value of "123456789" is 0xCBF43926). The memory format seals each network file with it, so that any
// tool (python's zlib.crc32, `crc32` from libarchive-zip-perl) can verify a file taken off the robot.

#include <cstdint>
#include <span>

namespace leash {

std::uint32_t crc32(std::span<const std::uint8_t> bytes);

}  // namespace leash
