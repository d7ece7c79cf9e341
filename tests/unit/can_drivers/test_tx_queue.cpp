// The TX ring: frames wait in order until written, a frame past its deadline is dropped and counted, a full ring
// refuses and counts, a write that fails for good is counted as an error.
#include <vector>

#include <catch2/catch.hpp>

#include "hal/can/transport/tx_queue.hpp"

using leash::hal::can::CanFrame;
using leash::hal::can::TxCounters;
using leash::hal::can::TxQueue;
using leash::hal::can::WriteResult;

namespace {

CanFrame frame_with_id(std::uint32_t id) {
  CanFrame frame;
  frame.id = id;
  return frame;
}

}  // namespace

TEST_CASE("TxQueue writes waiting frames oldest first and keeps them while the write must be retried") {
  TxQueue queue;
  TxCounters counters;
  REQUIRE(queue.push(frame_with_id(1), 1.0, counters));
  REQUIRE(queue.push(frame_with_id(2), 1.0, counters));
  CHECK(counters.queued == 2);

  std::vector<std::uint32_t> written;
  queue.flush(0.5, [&](const CanFrame&) { return WriteResult::retry; }, counters);
  CHECK(queue.size() == 2);
  queue.flush(0.6, [&](const CanFrame& frame) {
    written.push_back(frame.id);
    return WriteResult::written;
  }, counters);
  CHECK(written == std::vector<std::uint32_t>{1, 2});
  CHECK(counters.sent == 2);
  CHECK(queue.size() == 0);
}

TEST_CASE("TxQueue drops a frame still waiting after its deadline and counts it") {
  TxQueue queue;
  TxCounters counters;
  queue.push(frame_with_id(1), 0.010, counters);
  queue.push(frame_with_id(2), 0.030, counters);
  std::vector<std::uint32_t> written;
  queue.flush(0.020, [&](const CanFrame& frame) {
    written.push_back(frame.id);
    return WriteResult::written;
  }, counters);
  CHECK(written == std::vector<std::uint32_t>{2});
  CHECK(counters.dropped_deadline == 1);
  CHECK(counters.sent == 1);
}

TEST_CASE("TxQueue refuses a frame when full and counts it, and counts a failed write as an error") {
  TxQueue queue;
  TxCounters counters;
  for (std::size_t i = 0; i < TxQueue::kCapacity; ++i) REQUIRE(queue.push(frame_with_id(1), 1.0, counters));
  CHECK_FALSE(queue.push(frame_with_id(2), 1.0, counters));
  CHECK(counters.dropped_queue_full == 1);
  queue.flush(0.0, [](const CanFrame&) { return WriteResult::failed; }, counters);
  CHECK(counters.errors == TxQueue::kCapacity);
  CHECK(queue.size() == 0);
}
