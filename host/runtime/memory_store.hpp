#pragma once
// The runtime's learned memory on disk (host/memory_file): loaded once at start, saved on request (SIGUSR1), every
// autosave period and at shutdown, always atomically (write_file_atomically), so a kill -9 at any moment leaves the
// last complete save in place.
//
// Start-up rules: a missing file is a first boot (start empty, say so); a file that does not load (corrupt,
// truncated, another build's capacities, unreadable) refuses the start and is left untouched, because saving over
// it would destroy what the robot learned. Temporary files a killed save left behind (".<name>.tmp-XXXXXX") are
// removed first.
//
// The periodic save must not hold up the control loop: NetworkSaver encodes the network on the control thread into
// a buffer reserved at construction (no allocation; a few ms for a full network) and writes and fsyncs it on its own
// thread.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "firmware/common/capacity.hpp"
#include "firmware/model/network.hpp"
#include "host/memory_file/file_status.hpp"

namespace leash::runtime {

using RuntimeNetwork = Network<DefaultCapacity>;

enum class MemoryStart : std::uint8_t {
  loaded,   ///< the file's network replaced the empty one
  empty,    ///< no file: first boot
  refused,  ///< the file exists but does not load: do not start
};

struct MemoryStartResult {
  MemoryStart outcome = MemoryStart::refused;
  std::string message;            ///< one line for the log, naming the file
  std::size_t stale_removed = 0;  ///< temporary files of killed saves removed
};

/// Removes the temporaries write_file_atomically leaves when killed before its rename; the number removed.
std::size_t sweep_stale_temporaries(const std::filesystem::path& memory_file);

/// Sweeps, then loads `memory_file` into `network` (left as it was unless loaded).
MemoryStartResult start_memory(const std::filesystem::path& memory_file, RuntimeNetwork& network);

/// Writes the network atomically now, on the calling thread.
FileStatus save_memory(const std::filesystem::path& memory_file, const RuntimeNetwork& network);

class NetworkSaver {
 public:
  explicit NetworkSaver(std::filesystem::path memory_file);
  /// Finishes a save in progress, then stops the thread.
  ~NetworkSaver();
  NetworkSaver(const NetworkSaver&) = delete;
  NetworkSaver& operator=(const NetworkSaver&) = delete;

  /// Control thread: encodes `network` and hands it to the saving thread. False when a save is still in progress
  /// (ask again later) or the network was refused by the encoder (counted as a failure).
  bool request(const RuntimeNetwork& network);
  /// Blocks until no save is in progress.
  void wait_idle();

  std::uint64_t saves() const noexcept { return saves_.load(); }
  std::uint64_t failures() const noexcept { return failures_.load(); }
  /// The last failure's message, empty when none (any thread; copies under the lock).
  std::string last_failure() const;

 private:
  void run();

  std::filesystem::path path_;
  std::vector<std::uint8_t> buffer_;  ///< max_encoded_size bytes, reserved once
  std::size_t size_ = 0;
  std::atomic<bool> busy_{false};
  std::atomic<std::uint64_t> saves_{0};
  std::atomic<std::uint64_t> failures_{0};
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  bool quit_ = false;  ///< guarded by mutex_
  std::string last_failure_;  ///< guarded by mutex_
  std::thread thread_;
};

}  // namespace leash::runtime
