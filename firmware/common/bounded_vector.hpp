#pragma once
// A vector with a compile-time capacity and no heap: the storage is a std::array, the size a counter.
// push_back reports a full buffer instead of growing, so every caller decides what exhaustion means.

#include <array>
#include <cstddef>

namespace leash {

template <typename T, std::size_t kCapacity>
class BoundedVector {
 public:
  static constexpr std::size_t capacity() { return kCapacity; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == kCapacity; }

  /// Appends `value`; returns false (and changes nothing) when full.
  bool push_back(const T& value) {
    if (full()) return false;
    items_[size_++] = value;
    return true;
  }
  void clear() { size_ = 0; }
  /// Shrinks or grows within capacity; new elements keep whatever the storage held, so callers set them.
  void resize(std::size_t new_size) { size_ = new_size < kCapacity ? new_size : kCapacity; }

  T& operator[](std::size_t index) { return items_[index]; }
  const T& operator[](std::size_t index) const { return items_[index]; }
  T* begin() { return items_.data(); }
  T* end() { return items_.data() + size_; }
  const T* begin() const { return items_.data(); }
  const T* end() const { return items_.data() + size_; }

 private:
  std::array<T, kCapacity> items_{};
  std::size_t size_ = 0;
};

}  // namespace leash
