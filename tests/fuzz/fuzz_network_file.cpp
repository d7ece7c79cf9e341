// libFuzzer target for the learned network's file decoder (firmware/memory/network_codec.hpp, docs/memory-format.md):
// the bytes host/memory_file's load_network() hands it after reading a file.
//
// Before decoding, the harness seals the envelope of every input of at least a header and a CRC: the header's file
// size becomes the input's size, and the last four bytes its CRC-32. Without that, nearly every mutation would stop
// at size_mismatch or bad_crc, short of the payload walk (30 s from the seeds: 595 coverage features with the CRC
// sealed alone, 704 with both). tests/unit/memory covers those two checks.
//
// Checked on each input: a file decode() accepts re-encodes to exactly its bytes (an older version: to a current
// file that decodes to the same network), and a file it refuses leaves the network it was loaded into exactly as it
// was (it starts as the reference network, not empty, so that a partial load would show). A violation aborts, so
// libFuzzer records the input as a crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <vector>

#include "firmware/memory/little_endian.hpp"
#include "firmware/memory/network_header.hpp"
#include "tests/fuzz/network_file_reference.hpp"

namespace {

using leash::fuzz::FuzzNetwork;

void require(bool holds, const char* what) {
  if (holds) return;
  std::fprintf(stderr, "fuzz network file: %s\n", what);
  std::abort();
}

const FuzzNetwork& reference() {
  static const FuzzNetwork network = leash::fuzz::reference_network();
  return network;
}

const std::vector<std::uint8_t>& reference_file() {
  static const std::vector<std::uint8_t> bytes = leash::fuzz::file_of(reference());
  return bytes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  require(!reference_file().empty(), "the reference network does not encode");
  std::vector<std::uint8_t> file(data, data + size);
  if (file.size() >= leash::network_format::kMinimumBytes) {
    leash::store_le(std::span<std::uint8_t>(file), leash::network_format::kSizeOffset,
                    static_cast<std::uint32_t>(file.size()));
    leash::seal_crc(file);
  }

  FuzzNetwork network = reference();
  const leash::DecodeStatus status = leash::decode(std::span<const std::uint8_t>(file), network);
  require(status == leash::validate<leash::fuzz::FuzzCapacity>(file), "validate() and decode() disagree");
  if (status == leash::DecodeStatus::ok) {
    const std::vector<std::uint8_t> encoded = leash::fuzz::file_of(network);
    const auto version = leash::load_le<std::uint32_t>(std::span<const std::uint8_t>(file),
                                                       leash::network_format::kVersionOffset);
    if (version == leash::network_format::kVersion) {
      require(encoded == file, "an accepted file does not re-encode to its own bytes");
    } else {
      // An older version loads with the newer fields at their defaults and is saved as the current version.
      FuzzNetwork upgraded = reference();
      require(leash::decode(std::span<const std::uint8_t>(encoded), upgraded) == leash::DecodeStatus::ok &&
                  leash::fuzz::file_of(upgraded) == encoded,
              "an accepted older file does not upgrade to a current file of the same network");
    }
  } else {
    require(leash::fuzz::file_of(network) == reference_file(), "a refused file changed the network");
  }
  return 0;
}
