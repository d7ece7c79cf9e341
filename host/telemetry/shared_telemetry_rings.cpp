#include "host/telemetry/shared_telemetry_rings.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

namespace leash::telemetry {

struct SharedTelemetryRings::Layout {
  static constexpr std::uint64_t kMagic = 0x4C45415348544C32ULL;  // "LEASHTL2"
  std::uint64_t magic = kMagic;
  std::uint64_t size = sizeof(Layout);  ///< a build whose rings differ has another size
  std::atomic<std::uint64_t> writer_starts{0};
  std::atomic<bool> subscribers_found{false};
  std::atomic<std::uint64_t> heartbeats{0};
  TelemetryRings rings;
  RemoteJoyChannel remote_joy;
};

namespace {

std::runtime_error system_error(const std::string& what) {
  return std::runtime_error(what + ": " + std::strerror(errno));
}

}  // namespace

SharedTelemetryRings SharedTelemetryRings::create() {
  const int fd = ::memfd_create("leash-telemetry", MFD_CLOEXEC | MFD_ALLOW_SEALING);
  if (fd < 0) throw system_error("cannot create the telemetry shared memory");
  if (::ftruncate(fd, sizeof(Layout)) != 0) {
    ::close(fd);
    throw system_error("cannot size the telemetry shared memory");
  }
  // Sealed at its size: the writer process cannot shrink it under us (a shrunk mapping faults on access).
  ::fcntl(fd, F_ADD_SEALS, F_SEAL_SHRINK | F_SEAL_GROW | F_SEAL_SEAL);
  void* memory = ::mmap(nullptr, sizeof(Layout), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (memory == MAP_FAILED) {
    ::close(fd);
    throw system_error("cannot map the telemetry shared memory");
  }
  return {fd, new (memory) Layout()};
}

SharedTelemetryRings SharedTelemetryRings::attach(int fd) {
  struct stat status {};
  if (::fstat(fd, &status) != 0) throw system_error("telemetry shared memory: descriptor " + std::to_string(fd));
  if (static_cast<std::size_t>(status.st_size) != sizeof(Layout)) {
    throw std::runtime_error("telemetry shared memory: " + std::to_string(status.st_size) + " bytes, this build's are " +
                             std::to_string(sizeof(Layout)) + " (another build made it)");
  }
  void* memory = ::mmap(nullptr, sizeof(Layout), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (memory == MAP_FAILED) throw system_error("cannot map the telemetry shared memory");
  auto* layout = std::launder(static_cast<Layout*>(memory));
  if (layout->magic != Layout::kMagic || layout->size != sizeof(Layout)) {
    ::munmap(memory, sizeof(Layout));
    throw std::runtime_error("telemetry shared memory: not leash's telemetry rings, or another build's");
  }
  return {fd, layout};
}

SharedTelemetryRings::~SharedTelemetryRings() {
  if (layout_ != nullptr) ::munmap(layout_, sizeof(Layout));
  if (fd_ >= 0) ::close(fd_);
}

SharedTelemetryRings::SharedTelemetryRings(SharedTelemetryRings&& other) noexcept
    : fd_(other.fd_), layout_(other.layout_) {
  other.fd_ = -1;
  other.layout_ = nullptr;
}

TelemetryRings& SharedTelemetryRings::rings() { return layout_->rings; }
const TelemetryRings& SharedTelemetryRings::rings() const { return layout_->rings; }
RemoteJoyChannel& SharedTelemetryRings::remote_joy() { return layout_->remote_joy; }

void SharedTelemetryRings::mark_writer_ready(bool subscribers_found) {
  layout_->subscribers_found.store(subscribers_found);
  layout_->writer_starts.fetch_add(1);
}

bool SharedTelemetryRings::subscribers_found() const { return layout_->subscribers_found.load(); }

std::uint64_t SharedTelemetryRings::writer_starts() const { return layout_->writer_starts.load(); }

void SharedTelemetryRings::beat() { layout_->heartbeats.fetch_add(1, std::memory_order_relaxed); }

std::uint64_t SharedTelemetryRings::heartbeats() const { return layout_->heartbeats.load(std::memory_order_relaxed); }

}  // namespace leash::telemetry
