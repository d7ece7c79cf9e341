#pragma once
// Little-endian integers and floats, written and read one byte at a time, so a network file means the same on
// any machine whatever its endianness or alignment rules. Floats travel as their IEEE 754 binary32 bit pattern
// (std::bit_cast), so every value, -0 included, comes back bit for bit.

#include <bit>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

namespace leash {

static_assert(std::numeric_limits<float>::is_iec559 && sizeof(float) == 4, "the format stores IEEE 754 binary32");

/// The unsigned widths the format uses.
template <class T>
concept WireUnsigned =
    std::same_as<T, std::uint8_t> || std::same_as<T, std::uint16_t> || std::same_as<T, std::uint32_t>;

/// Precondition: offset + sizeof(T) <= bytes.size().
template <WireUnsigned T>
constexpr T load_le(std::span<const std::uint8_t> bytes, std::size_t offset) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) value |= static_cast<std::uint32_t>(bytes[offset + i]) << (8U * i);
  return static_cast<T>(value);
}

/// Precondition: offset + sizeof(T) <= bytes.size().
template <WireUnsigned T>
constexpr void store_le(std::span<std::uint8_t> bytes, std::size_t offset, T value) {
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    bytes[offset + i] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(value) >> (8U * i));
  }
}

/// Appends values to a span. The wire width is the argument's type, so `write(std::uint16_t{n})` is 2 bytes and a
/// plain int does not compile. It never writes past the span's end: bytes that do not fit are dropped, which a
/// caller that sized the span exactly (encoded_size()) never causes.
class ByteWriter {
 public:
  explicit ByteWriter(std::span<std::uint8_t> out) : out_(out) {}

  template <WireUnsigned T>
  void write(T value) {
    if (out_.size() - position_ < sizeof(T)) {
      position_ = out_.size();
      return;
    }
    store_le(out_, position_, value);
    position_ += sizeof(T);
  }
  void write(float value) { write(std::bit_cast<std::uint32_t>(value)); }

 private:
  std::span<std::uint8_t> out_;
  std::size_t position_ = 0;
};

/// Reads values in order from a span. Each read returns false, leaving `value` untouched, when fewer bytes remain
/// than its type needs.
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> in) : in_(in) {}

  template <WireUnsigned T>
  [[nodiscard]] bool read(T& value) {
    if (remaining() < sizeof(T)) return false;
    value = load_le<T>(in_, position_);
    position_ += sizeof(T);
    return true;
  }
  [[nodiscard]] bool read(float& value) {
    std::uint32_t bits = 0;
    if (!read(bits)) return false;
    value = std::bit_cast<float>(bits);
    return true;
  }

  std::size_t remaining() const { return in_.size() - position_; }

 private:
  std::span<const std::uint8_t> in_;
  std::size_t position_ = 0;
};

}  // namespace leash
