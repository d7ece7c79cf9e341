// A bad file is refused with the status that names what is wrong with it, and the network that was running
// before stays bit for bit as it was: decode() checks everything before it writes anything.
#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "firmware/memory/network_codec.hpp"
#include "tests/support/small_capacity.hpp"
#include "tests/unit/memory/network_fixture.hpp"

using namespace leash;
using namespace leash::test;
using namespace leash::network_format;
using Small = Network<SmallCapacity>;

namespace {

const NetworkRecipe kFileRecipe{6, 12, 3, 1};
const NetworkRecipe kRunningRecipe{5, 10, 4, 2};

struct LargerCapacity : SmallCapacity {
  static constexpr std::size_t place_cells = 12;
};

/// A network loaded from another memory than the files under test, so that a partial write of a bad file would
/// show in its re-encoding.
class RunningNetwork {
 public:
  RunningNetwork() {
    Small learned;
    learn(learned, kRunningRecipe);
    REQUIRE(decode(std::span<const std::uint8_t>(encode_to_bytes(learned)), network_) == DecodeStatus::ok);
    bytes_ = encode_to_bytes(network_);
  }

  /// Decodes `file` into the running network and checks the status and that nothing changed.
  void expect_rejected(const std::vector<std::uint8_t>& file, DecodeStatus expected) {
    const DecodeStatus status = decode(std::span<const std::uint8_t>(file), network_);
    if (status != expected) FAIL_CHECK("got '" << to_string(status) << "', expected '" << to_string(expected) << "'");
    if (encode_to_bytes(network_) != bytes_) FAIL_CHECK("the running network changed");
  }

 private:
  Small network_;
  std::vector<std::uint8_t> bytes_;
};

struct FileUnderTest {
  FileUnderTest() {
    learn(network, kFileRecipe);
    bytes = encode_to_bytes(network);
  }
  std::size_t first_cell_offset() const { return kHeaderBytes + kFileRecipe.distinct_views * kPrototypeBytes; }
  /// Weights come last: context_count x (inputs + place cells + 1) f32 before the CRC.
  std::size_t first_context_weight_offset() const {
    return bytes.size() - kCrcBytes -
           kFileRecipe.contexts * (context_input_size<SmallCapacity> + kFileRecipe.place_cells + 1) * kFloatBytes;
  }
  std::size_t first_inhibition_weight_offset() const {
    return first_context_weight_offset() + kFileRecipe.contexts * context_input_size<SmallCapacity> * kFloatBytes;
  }
  std::size_t last_vigilance_weight_offset() const { return bytes.size() - kCrcBytes - kFloatBytes; }

  Small network;
  std::vector<std::uint8_t> bytes;
};

}  // namespace

TEST_CASE("A file cut at any length is too short or of the wrong size") {
  RunningNetwork running;
  const FileUnderTest file;
  for (std::size_t length = 0; length < file.bytes.size(); ++length) {
    INFO("length " << length);
    const std::vector<std::uint8_t> truncated(file.bytes.begin(),
                                              file.bytes.begin() + static_cast<std::ptrdiff_t>(length));
    running.expect_rejected(truncated, length < kMinimumBytes ? DecodeStatus::too_short : DecodeStatus::size_mismatch);
  }
}

TEST_CASE("Trailing bytes are a size mismatch, even when the header's size and the CRC cover them") {
  RunningNetwork running;
  for (const std::size_t extra : {1U, 4U, 100U}) {
    FileUnderTest file;
    file.bytes.insert(file.bytes.end() - static_cast<std::ptrdiff_t>(kCrcBytes), extra, std::uint8_t{0});
    running.expect_rejected(file.bytes, DecodeStatus::size_mismatch);
    overwrite(file.bytes, kSizeOffset, static_cast<std::uint32_t>(file.bytes.size()));
    reseal(file.bytes);
    running.expect_rejected(file.bytes, DecodeStatus::size_mismatch);
  }
}

TEST_CASE("A flipped bit anywhere is caught") {
  RunningNetwork running;
  const FileUnderTest file;
  // One bit per byte, a different bit in consecutive bytes: every byte of the file and every bit position.
  for (std::size_t offset = 0; offset < file.bytes.size(); ++offset) {
    INFO("byte " << offset);
    std::vector<std::uint8_t> flipped = file.bytes;
    flipped[offset] = static_cast<std::uint8_t>(flipped[offset] ^ (1U << (offset % 8)));
    DecodeStatus expected = DecodeStatus::bad_crc;
    if (offset < kVersionOffset) expected = DecodeStatus::bad_magic;
    else if (offset < kSizeOffset) {
      // A flip that lands on another version this build reads (3 -> 2) is caught by the CRC instead.
      const std::uint32_t version = load_le<std::uint32_t>(std::span<const std::uint8_t>(flipped), kVersionOffset);
      if (version < kOldestVersion || version > kVersion) expected = DecodeStatus::unsupported_version;
    } else if (offset < kPlaceCellCapacityOffset) expected = DecodeStatus::size_mismatch;
    running.expect_rejected(flipped, expected);
  }
}

TEST_CASE("Another file format is refused by its magic or its version") {
  RunningNetwork running;
  FileUnderTest file;
  SECTION("magic") {
    file.bytes[0] = 'X';
    running.expect_rejected(file.bytes, DecodeStatus::bad_magic);
  }
  for (const std::uint32_t version : {0U, 4U, 0xFFFFFFFFU}) {
    SECTION("version " + std::to_string(version)) {
      overwrite(file.bytes, kVersionOffset, version);
      running.expect_rejected(file.bytes, DecodeStatus::unsupported_version);
      reseal(file.bytes);
      running.expect_rejected(file.bytes, DecodeStatus::unsupported_version);
    }
  }
}

TEST_CASE("A file written with other capacities is refused, even with a correct CRC") {
  RunningNetwork running;
  for (const std::size_t offset : {kPlaceCellCapacityOffset, kPrototypeCapacityOffset, kContextCapacityOffset,
                                   kLandmarksPerPlaceOffset, kLocalViewSizeOffset, kContextInputsOffset}) {
    FileUnderTest file;
    INFO("capacity field at " << offset);
    overwrite(file.bytes, offset, load_le<std::uint32_t>(std::span<const std::uint8_t>(file.bytes), offset) + 1U);
    reseal(file.bytes);
    running.expect_rejected(file.bytes, DecodeStatus::capacity_mismatch);
  }
  SECTION("a genuine file from a build with more place cells") {
    Network<LargerCapacity> other;
    learn(other, kFileRecipe);
    running.expect_rejected(encode_to_bytes(other), DecodeStatus::capacity_mismatch);
  }
}

TEST_CASE("Counts over capacity are refused, even with a correct CRC") {
  RunningNetwork running;
  const auto over = [](std::size_t capacity) { return static_cast<std::uint32_t>(capacity + 1); };
  for (const auto& [offset, count] : {std::pair{kPrototypeCountOffset, over(SmallCapacity::landmark_prototypes)},
                                      std::pair{kPlaceCellCountOffset, over(SmallCapacity::place_cells)},
                                      std::pair{kContextCountOffset, over(SmallCapacity::contexts)}}) {
    FileUnderTest file;
    INFO("count field at " << offset);
    overwrite(file.bytes, offset, count);
    reseal(file.bytes);
    running.expect_rejected(file.bytes, DecodeStatus::count_exceeds_capacity);
  }
  SECTION("a place cell with more landmarks than a panorama holds") {
    FileUnderTest file;
    const auto too_many = static_cast<std::uint16_t>(SmallCapacity::landmarks_per_place + 1);
    overwrite(file.bytes, file.first_cell_offset(), too_many);
    reseal(file.bytes);
    running.expect_rejected(file.bytes, DecodeStatus::count_exceeds_capacity);
  }
}

TEST_CASE("Values the network cannot hold are refused, even with a correct CRC") {
  RunningNetwork running;
  FileUnderTest file;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float infinity = std::numeric_limits<float>::infinity();
  const std::size_t first_pair = file.first_cell_offset() + kLandmarkCountBytes;
  const std::size_t first_orientation =
      first_pair + file.network.place_cells.cell(0).size() * kStoredLandmarkBytes;

  SECTION("a prototype index out of range") {
    overwrite(file.bytes, first_pair, static_cast<std::uint16_t>(kFileRecipe.distinct_views));
  }
  SECTION("an azimuth neuron past the ring") { file.bytes[first_pair + 2] = 72; }
  SECTION("a NaN orientation") { overwrite(file.bytes, first_orientation, nan); }
  SECTION("a home context past the contexts in use") {
    overwrite(file.bytes, first_orientation + kFloatBytes, static_cast<std::uint16_t>(kFileRecipe.contexts));
  }
  SECTION("an infinite orientation") { overwrite(file.bytes, first_orientation, -infinity); }
  SECTION("a gripper-context inhibition above 1") {
    overwrite(file.bytes, first_orientation + kFloatBytes + kHomeContextBytes, 1.5F);
  }
  SECTION("a NaN gripper-context inhibition") {
    overwrite(file.bytes, first_orientation + kFloatBytes + kHomeContextBytes + 2 * kFloatBytes, nan);
  }
  SECTION("a prototype value above 1") { overwrite(file.bytes, kHeaderBytes, 1.5F); }
  SECTION("a negative prototype value") { overwrite(file.bytes, kHeaderBytes + 4 * kFloatBytes, -0.25F); }
  SECTION("a NaN prototype value") { overwrite(file.bytes, kHeaderBytes + kPrototypeBytes - kFloatBytes, nan); }
  SECTION("a NaN context weight") { overwrite(file.bytes, file.first_context_weight_offset(), nan); }
  SECTION("an infinite inhibition weight") { overwrite(file.bytes, file.first_inhibition_weight_offset(), infinity); }
  SECTION("a NaN vigilance weight") { overwrite(file.bytes, file.last_vigilance_weight_offset(), nan); }
  reseal(file.bytes);
  running.expect_rejected(file.bytes, DecodeStatus::invalid_content);
}

TEST_CASE("Every status has a readable name") {
  for (const DecodeStatus status :
       {DecodeStatus::ok, DecodeStatus::too_short, DecodeStatus::bad_magic, DecodeStatus::unsupported_version,
        DecodeStatus::size_mismatch, DecodeStatus::bad_crc, DecodeStatus::capacity_mismatch,
        DecodeStatus::count_exceeds_capacity, DecodeStatus::invalid_content}) {
    CHECK(std::string(to_string(status)).find("unknown") == std::string::npos);
  }
  CHECK(std::string(to_string(DecodeStatus::bad_crc)).find("CRC") != std::string::npos);
}
