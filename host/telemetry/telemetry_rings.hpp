#pragma once
// The rings between the control thread and the thread that writes DDS, with their counts: fixed memory, no lock, no
// system call on either side. In process they live on the heap (TelemetryPublisher owns them); out of process, in
// shared memory (SharedTelemetryRings), so the DDS writer can be another process that dies without taking the
// control loop with it (telemetry_bridge.hpp). Everything in here is address-free: lock-free atomics and plain
// values, so it works the same mapped at different addresses in two processes.

#include <atomic>
#include <cstdint>

#include "host/telemetry/spsc_queue.hpp"
#include "host/telemetry/telemetry_snapshot.hpp"

namespace leash::telemetry {

struct PublisherStats {
  std::uint64_t streams_queued = 0;
  std::uint64_t streams_dropped = 0;  ///< the control thread found the stream ring full
  std::uint64_t events_queued = 0;
  std::uint64_t events_dropped = 0;   ///< the control thread found the event ring full
  std::uint64_t write_errors = 0;     ///< dds_write failures
};

class TelemetryRings {
 public:
  static constexpr std::size_t kStreamSlots = 8;    ///< 0.4 s of 20 Hz samples
  static constexpr std::size_t kEventSlots = 256;

  /// Producer (the control thread): copies the value into its ring; false, and a counted drop, when it is full.
  bool push(const StreamSample& sample) { return push_counted(streams_, sample, streams_queued_, streams_dropped_); }
  bool push(const TelemetryEvent& event) { return push_counted(events_, event, events_queued_, events_dropped_); }
  /// Consumer (the DDS writer): false when the ring is empty.
  bool pop(StreamSample& sample) { return streams_.try_pop(sample); }
  bool pop(TelemetryEvent& event) { return events_.try_pop(event); }
  /// Producer: the next push(stream) would drop.
  bool streams_full() const { return streams_.full(); }
  /// Any side: the consumer has taken everything pushed.
  bool empty() const { return streams_.empty() && events_.empty(); }

  /// Any side: queued and dropped so far (write_errors is the writer's own, 0 here).
  PublisherStats counts() const {
    return {streams_queued_.load(), streams_dropped_.load(), events_queued_.load(), events_dropped_.load(), 0};
  }

 private:
  template <class Ring, class Value>
  static bool push_counted(Ring& ring, const Value& value, std::atomic<std::uint64_t>& queued,
                           std::atomic<std::uint64_t>& dropped) {
    if (!ring.try_push(value)) {
      dropped.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    queued.fetch_add(1, std::memory_order_relaxed);
    return true;
  }

  static_assert(std::atomic<std::uint64_t>::is_always_lock_free && std::atomic<std::size_t>::is_always_lock_free,
                "a lock-based atomic is not address-free: it would not work in shared memory");

  SpscQueue<StreamSample, kStreamSlots> streams_;
  SpscQueue<TelemetryEvent, kEventSlots> events_;
  std::atomic<std::uint64_t> streams_queued_{0};
  std::atomic<std::uint64_t> streams_dropped_{0};
  std::atomic<std::uint64_t> events_queued_{0};
  std::atomic<std::uint64_t> events_dropped_{0};
};

}  // namespace leash::telemetry
