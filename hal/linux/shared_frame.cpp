#include "hal/linux/shared_frame.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>
#include <stdexcept>

namespace leash::hal {
namespace {

std::string failure(const char* call, const std::string& path) {
  return std::string(call) + " " + path + ": " + std::strerror(errno);
}

void* map(int descriptor, int protection) {
  void* address = mmap(nullptr, sizeof(SharedFrameLayout), protection, MAP_SHARED, descriptor, 0);
  return address == MAP_FAILED ? nullptr : address;
}

}  // namespace

SharedFrameMapping::~SharedFrameMapping() { reset(); }

std::string SharedFrameMapping::create(const std::string& path) {
  // Written under a temporary name and renamed over the path: a reader still mapping an older file keeps that
  // (whole) file instead of seeing it truncated under it, which would be SIGBUS.
  const std::string temporary = path + ".new";
  const int descriptor = ::open(temporary.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (descriptor < 0) return failure("open", temporary);
  if (ftruncate(descriptor, sizeof(SharedFrameLayout)) != 0) {
    const std::string message = failure("ftruncate", temporary);
    ::close(descriptor);
    return message;
  }
  void* address = map(descriptor, PROT_READ | PROT_WRITE);
  const std::string message = address == nullptr ? failure("mmap", temporary) : std::string();
  ::close(descriptor);
  if (address == nullptr) return message;
  layout_ = new (address) SharedFrameLayout;
  if (std::rename(temporary.c_str(), path.c_str()) != 0) return failure("rename to", path);
  return {};
}

std::string SharedFrameMapping::open_existing(const std::string& path) {
  const int descriptor = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (descriptor < 0) return failure("open", path);
  struct stat status {};
  if (fstat(descriptor, &status) != 0 || static_cast<std::size_t>(status.st_size) != sizeof(SharedFrameLayout)) {
    ::close(descriptor);
    return path + " is not a leash frame file (wrong size)";
  }
  void* address = map(descriptor, PROT_READ);
  const std::string message = address == nullptr ? failure("mmap", path) : std::string();
  ::close(descriptor);
  if (address == nullptr) return message;
  auto* layout = static_cast<SharedFrameLayout*>(address);
  if (layout->magic != kSharedFrameMagic || layout->version != kSharedFrameVersion) {
    munmap(address, sizeof(SharedFrameLayout));
    return path + " is not a leash frame file (magic or version)";
  }
  layout_ = layout;
  inode_ = status.st_ino;
  return {};
}

bool SharedFrameMapping::replaced(const std::string& path) const noexcept {
  struct stat status {};
  return layout_ != nullptr && (stat(path.c_str(), &status) != 0 || status.st_ino != inode_);
}

void SharedFrameMapping::reset() noexcept {
  if (layout_ != nullptr) munmap(layout_, sizeof(SharedFrameLayout));
  layout_ = nullptr;
}

SharedFrameWriter::SharedFrameWriter(const std::string& path) {
  const std::string message = mapping_.create(path);
  if (!message.empty()) throw std::runtime_error("camera frame file: " + message);
}

void SharedFrameWriter::publish(const GrayImage& image, float pan_angle_rad, double stamp_s) noexcept {
  SharedFrameLayout& layout = *mapping_.layout();
  const std::uint64_t sequence = layout.sequence.load(std::memory_order_relaxed);
  layout.sequence.store(sequence + 1, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  layout.stamp_s = stamp_s;
  layout.pan_angle_rad = pan_angle_rad;
  std::memcpy(layout.pixels, image.pixels.data(), image.pixels.size());
  layout.sequence.store(sequence + 2, std::memory_order_release);
  ++published_;
}

}  // namespace leash::hal
