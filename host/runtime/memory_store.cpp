#include "host/runtime/memory_store.hpp"

#include <span>
#include <system_error>
#include <utility>

#include "firmware/memory/network_codec.hpp"
#include "host/memory_file/network_file.hpp"
#include "host/memory_file/write_file_atomically.hpp"

namespace leash::runtime {

std::size_t sweep_stale_temporaries(const std::filesystem::path& memory_file) {
  // write_file_atomically's temporaries are ".<name>.tmp-XXXXXX" beside the target.
  const std::string prefix = "." + memory_file.filename().string() + ".tmp-";
  const std::filesystem::path directory =
      memory_file.has_parent_path() ? memory_file.parent_path() : std::filesystem::path(".");
  std::size_t removed = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
        std::filesystem::remove(entry.path(), error)) {
      ++removed;
    }
  }
  return removed;
}

MemoryStartResult start_memory(const std::filesystem::path& memory_file, RuntimeNetwork& network) {
  MemoryStartResult result;
  result.stale_removed = sweep_stale_temporaries(memory_file);
  const FileStatus loaded = load_network(memory_file, network);
  if (loaded.ok()) {
    result.outcome = MemoryStart::loaded;
    result.message = "memory: loaded " + memory_file.string() + ": " + std::to_string(network.place_cells.size()) +
                     " place cells, " + std::to_string(network.contexts.size()) + " contexts";
  } else if (loaded.error == FileError::not_found) {
    result.outcome = MemoryStart::empty;
    result.message = "memory: no file at " + memory_file.string() + ": starting with an empty memory";
  } else {
    result.outcome = MemoryStart::refused;
    result.message = "memory: refusing to start, the file is kept as it is: " + loaded.message;
  }
  return result;
}

FileStatus save_memory(const std::filesystem::path& memory_file, const RuntimeNetwork& network) {
  return save_network(memory_file, network);
}

NetworkSaver::NetworkSaver(std::filesystem::path memory_file)
    : path_(std::move(memory_file)), buffer_(max_encoded_size<DefaultCapacity>), thread_([this] { run(); }) {}

NetworkSaver::~NetworkSaver() {
  {
    const std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

bool NetworkSaver::request(const RuntimeNetwork& network) {
  if (busy_.load(std::memory_order_acquire)) return false;
  const EncodeResult encoded = encode(network, std::span<std::uint8_t>(buffer_));
  if (!encoded.ok()) {
    failures_.fetch_add(1);
    const std::lock_guard lock(mutex_);
    last_failure_ = "save network to " + path_.string() + ": " + to_string(encoded.status);
    return false;
  }
  {
    const std::lock_guard lock(mutex_);
    size_ = encoded.size_bytes;
    busy_.store(true, std::memory_order_release);
  }
  wake_.notify_one();
  return true;
}

void NetworkSaver::wait_idle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return !busy_.load(); });
}

std::string NetworkSaver::last_failure() const {
  const std::lock_guard lock(mutex_);
  return last_failure_;
}

void NetworkSaver::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return quit_ || busy_.load(); });
    if (busy_.load()) {
      const std::size_t size = size_;
      lock.unlock();
      // The buffer is the control thread's only while busy_ is false, so it is not touched while written out.
      const FileStatus status = write_file_atomically(path_, std::span<const std::uint8_t>(buffer_.data(), size));
      lock.lock();
      if (status.ok()) {
        saves_.fetch_add(1);
      } else {
        failures_.fetch_add(1);
        last_failure_ = status.message;
      }
      busy_.store(false, std::memory_order_release);
      idle_.notify_all();
    }
    if (quit_) return;
  }
}

}  // namespace leash::runtime
