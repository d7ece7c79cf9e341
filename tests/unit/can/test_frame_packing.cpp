// The bit packing under every message (hal/can/codec/frame_packing.hpp): little-endian placement, two's complement,
// rounding ties to even as cantools does, range and finiteness checks, the first error kept.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <string_view>

#include "hal/can/codec/frame_packing.hpp"

using namespace leash::hal::can;

namespace {

constexpr SignalLayout kWord{.name = "word", .start_bit = 8, .length_bits = 16, .raw_maximum = 0xFFFF};
constexpr SignalLayout kSigned{.name = "signed", .start_bit = 28, .length_bits = 8, .type = SignalType::signed_integer,
                               .raw_minimum = -128, .raw_maximum = 127};
constexpr SignalLayout kHalves{.name = "halves", .start_bit = 40, .length_bits = 8, .factor = 0.5, .offset = -10.0,
                               .raw_minimum = 0, .raw_maximum = 40};
constexpr SignalLayout kFloat{.name = "float", .start_bit = 32, .length_bits = 32, .type = SignalType::float32};
constexpr std::array kSignals{kWord, kSigned, kHalves};
constexpr MessageLayout kMessage{"Test", 0x0A, 8, 0, kSignals};

CanFrame frame_with(std::array<std::uint8_t, 8> data, std::uint32_t id = 0x4A, std::uint8_t dlc = 8) {
  return CanFrame{id, dlc, data};
}

}  // namespace

TEST_CASE("Frame packing: signals land little-endian at their start bit") {
  FrameWriter writer(2, kMessage);
  writer.put_integer(kWord, 0x1234);
  writer.put_integer(kSigned, -2);
  writer.put_scaled(kHalves, 0.5F);  // (0.5 + 10) / 0.5 = raw 21
  const Encoded encoded = writer.finish();
  REQUIRE(encoded.ok());
  CHECK(encoded.frame.id == 0x4A);  // node 2 << 5 | 0x0A
  CHECK(encoded.frame.dlc == 8);
  // raw -2 in 8 bits is 0xFE, from bit 28: the high nibble of byte 3 and the low nibble of byte 4.
  const std::array<std::uint8_t, 8> expected{0x00, 0x34, 0x12, 0xE0, 0x0F, 21, 0x00, 0x00};
  CHECK(encoded.frame.data == expected);
}

TEST_CASE("Frame packing: a reader sign-extends and scales what a writer packed") {
  FrameReader reader(2, kMessage, frame_with({0x00, 0x34, 0x12, 0xE0, 0x0F, 21, 0x00, 0x00}));
  CHECK(reader.integer(kWord) == 0x1234);
  CHECK(reader.integer(kSigned) == -2);
  CHECK(reader.scaled(kHalves) == 0.5F);
  CHECK(reader.finish(0).ok());
}

TEST_CASE("Frame packing: the extremes of a signed field read back") {
  FrameWriter writer(2, kMessage);
  writer.put_integer(kSigned, -128);
  FrameReader low(2, kMessage, writer.finish().frame);
  CHECK(low.integer(kSigned) == -128);

  FrameWriter high_writer(2, kMessage);
  high_writer.put_integer(kSigned, 127);
  FrameReader high(2, kMessage, high_writer.finish().frame);
  CHECK(high.integer(kSigned) == 127);
}

TEST_CASE("Frame packing: scaled values round to nearest with ties to even, like Python's round") {
  const auto raw_of = [](float physical) {
    FrameWriter writer(2, kMessage);
    writer.put_scaled(kHalves, physical);
    return writer.finish().frame.data[5];
  };
  CHECK(raw_of(0.24F) == 20);   // raw 20.48
  CHECK(raw_of(0.26F) == 21);   // raw 20.52
  CHECK(raw_of(0.25F) == 20);   // raw 20.5: the even neighbour
  CHECK(raw_of(0.75F) == 22);   // raw 21.5: the even neighbour
  CHECK(raw_of(-10.0F) == 0);   // the minimum
  CHECK(raw_of(10.0F) == 40);   // the maximum
}

TEST_CASE("Frame packing: a value outside the raw range is out_of_range and leaves no frame") {
  FrameWriter above(2, kMessage);
  above.put_scaled(kHalves, 10.3F);  // raw 40.6 rounds to 41
  const Encoded encoded = above.finish();
  CHECK(encoded.error == CodecError::out_of_range);
  CHECK(encoded.frame.id == 0);
  CHECK(encoded.frame.dlc == 0);

  FrameWriter below(2, kMessage);
  below.put_scaled(kHalves, -10.3F);
  CHECK(below.finish().error == CodecError::out_of_range);

  FrameWriter integer(2, kMessage);
  integer.put_integer(kSigned, 128);
  CHECK(integer.finish().error == CodecError::out_of_range);

  FrameWriter huge(2, kMessage);
  huge.put_scaled(kHalves, std::numeric_limits<float>::max());
  CHECK(huge.finish().error == CodecError::out_of_range);
}

TEST_CASE("Frame packing: NaN and infinity are not_finite, in scaled and float signals") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (const float bad : {nan, inf, -inf}) {
    FrameWriter scaled(2, kMessage);
    scaled.put_scaled(kHalves, bad);
    CHECK(scaled.finish().error == CodecError::not_finite);
    FrameWriter single(2, kMessage);
    single.put_float32(kFloat, bad);
    CHECK(single.finish().error == CodecError::not_finite);
  }
}

TEST_CASE("Frame packing: the first error is the one reported") {
  FrameWriter writer(2, kMessage);
  writer.put_integer(kSigned, 500);
  writer.put_scaled(kHalves, std::numeric_limits<float>::quiet_NaN());
  CHECK(writer.finish().error == CodecError::out_of_range);
}

TEST_CASE("Frame packing: a float signal is its IEEE bits") {
  FrameWriter writer(2, kMessage);
  writer.put_float32(kFloat, -2.25F);  // 0xC0100000
  const Encoded encoded = writer.finish();
  REQUIRE(encoded.ok());
  CHECK(encoded.frame.data[4] == 0x00);
  CHECK(encoded.frame.data[5] == 0x00);
  CHECK(encoded.frame.data[6] == 0x10);
  CHECK(encoded.frame.data[7] == 0xC0);
  FrameReader reader(2, kMessage, encoded.frame);
  CHECK(reader.float32(kFloat) == -2.25F);
}

TEST_CASE("Frame packing: a received NaN or infinity in a float signal is not_finite") {
  FrameReader nan(2, kMessage, frame_with({0, 0, 0, 0, 0x00, 0x00, 0xC0, 0x7F}));  // quiet NaN
  CHECK(std::isnan(nan.float32(kFloat)));
  CHECK(nan.finish(0).error == CodecError::not_finite);
  FrameReader inf(2, kMessage, frame_with({0, 0, 0, 0, 0x00, 0x00, 0x80, 0xFF}));  // -infinity
  inf.float32(kFloat);
  CHECK(inf.finish(0).error == CodecError::not_finite);
}

TEST_CASE("Frame packing: a received raw value outside the range is out_of_range") {
  FrameReader reader(2, kMessage, frame_with({0, 0, 0, 0, 0, 41, 0, 0}));
  reader.scaled(kHalves);
  const auto decoded = reader.finish(7);
  CHECK(decoded.error == CodecError::out_of_range);
  CHECK(decoded.message == 0);  // no value leaks out of a failed decode
}

TEST_CASE("Frame packing: the reader checks node id, then frame id, then length") {
  const CanFrame good = frame_with({});
  CHECK(FrameReader(2, kMessage, good).finish(0).ok());
  CHECK(FrameReader(64, kMessage, good).finish(0).error == CodecError::invalid_node_id);
  CHECK(FrameReader(3, kMessage, good).finish(0).error == CodecError::wrong_id);
  CHECK(FrameReader(2, kMessage, frame_with({}, 0x4B)).finish(0).error == CodecError::wrong_id);
  CHECK(FrameReader(2, kMessage, frame_with({}, 0x4A, 7)).finish(0).error == CodecError::wrong_length);
  CHECK(FrameReader(2, kMessage, frame_with({}, 0x4A, 15)).finish(0).error == CodecError::wrong_length);
  CHECK(FrameReader(2, kMessage, frame_with({}, 0x7FF + 0x4A)).finish(0).error == CodecError::wrong_id);
}

TEST_CASE("Frame packing: a writer for a node id above 63 makes no frame") {
  FrameWriter writer(64, kMessage);
  writer.put_integer(kWord, 1);
  CHECK(writer.finish().error == CodecError::invalid_node_id);
}

TEST_CASE("Frame packing: a frame shorter than 8 bytes keeps the bytes past its dlc zero") {
  static constexpr SignalLayout kLow{.name = "low", .start_bit = 0, .length_bits = 16, .raw_maximum = 0xFFFF};
  static constexpr std::array kLowOnly{kLow};
  static constexpr MessageLayout kShort{"Short", 0x01, 2, 0, kLowOnly};
  FrameWriter writer(0, kShort);
  writer.put_integer(kLow, 0xBEEF);
  const Encoded encoded = writer.finish();
  REQUIRE(encoded.ok());
  CHECK(encoded.frame.dlc == 2);
  const std::array<std::uint8_t, 8> expected{0xEF, 0xBE, 0, 0, 0, 0, 0, 0};
  CHECK(encoded.frame.data == expected);
}

TEST_CASE("Frame packing: every codec error has its own name for logs and counters") {
  CHECK(std::string_view(to_string(CodecError::none)) == "none");
  CHECK(std::string_view(to_string(CodecError::invalid_node_id)) == "invalid_node_id");
  CHECK(std::string_view(to_string(CodecError::wrong_id)) == "wrong_id");
  CHECK(std::string_view(to_string(CodecError::wrong_length)) == "wrong_length");
  CHECK(std::string_view(to_string(CodecError::out_of_range)) == "out_of_range");
  CHECK(std::string_view(to_string(CodecError::not_finite)) == "not_finite");
  CHECK(std::string_view(to_string(static_cast<CodecError>(200))) == "unknown");
}
