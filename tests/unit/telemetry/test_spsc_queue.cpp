#include <catch2/catch.hpp>

#include <thread>

#include "host/telemetry/spsc_queue.hpp"

using leash::telemetry::SpscQueue;

TEST_CASE("A full SPSC queue refuses the value instead of overwriting") {
  SpscQueue<int, 3> queue;
  CHECK(queue.try_push(1));
  CHECK(queue.try_push(2));
  CHECK(queue.try_push(3));
  CHECK_FALSE(queue.try_push(4));
  int value = 0;
  REQUIRE(queue.try_pop(value));
  CHECK(value == 1);
  CHECK(queue.try_push(5));
  for (int expected : {2, 3, 5}) {
    REQUIRE(queue.try_pop(value));
    CHECK(value == expected);
  }
  CHECK_FALSE(queue.try_pop(value));
  CHECK(queue.empty());
}

TEST_CASE("An SPSC queue passes every value between two threads in order") {
  SpscQueue<long, 16> queue;
  constexpr long kCount = 200000;
  std::thread producer([&] {
    for (long i = 0; i < kCount;) {
      if (queue.try_push(i)) ++i;
    }
  });
  long expected = 0;
  long value = 0;
  bool ordered = true;
  while (expected < kCount) {
    if (queue.try_pop(value)) {
      ordered = ordered && value == expected;
      ++expected;
    }
  }
  producer.join();
  CHECK(ordered);
  CHECK(queue.empty());
}
