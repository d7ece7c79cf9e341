// The triple buffer between remote teaching's DDS reader and the control loop (host/telemetry/latest_value.hpp).

#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <new>
#include <thread>

#include "host/telemetry/latest_value.hpp"

using leash::telemetry::LatestValue;

TEST_CASE("The newest value is taken once, and a value not taken is replaced") {
  LatestValue<int> latest;
  int value = 0;
  CHECK_FALSE(latest.take(value));
  latest.store(1);
  latest.store(2);
  REQUIRE(latest.take(value));
  CHECK(value == 2);
  CHECK_FALSE(latest.take(value));
  latest.store(3);
  REQUIRE(latest.take(value));
  CHECK(value == 3);
}

TEST_CASE("Across threads every taken value is whole and the values taken only grow") {
  struct Pair {
    std::uint64_t a = 0;
    std::uint64_t b = 0;  ///< always a * 3: a torn value would break it
  };
  LatestValue<Pair> latest;
  constexpr std::uint64_t kCount = 200'000;
  std::thread producer([&] {
    for (std::uint64_t i = 1; i <= kCount; ++i) latest.store({i, i * 3});
  });
  std::uint64_t last = 0;
  bool whole = true;
  bool growing = true;
  Pair value;
  while (last < kCount) {
    if (!latest.take(value)) continue;
    whole = whole && value.b == value.a * 3;
    growing = growing && value.a > last;
    last = value.a;
  }
  producer.join();
  CHECK(whole);
  CHECK(growing);
  CHECK(last == kCount);
}

TEST_CASE("Producers killed in the middle of a store, one after another, never leave a torn or old value") {
  struct Pair {
    std::uint64_t a = 0;
    std::uint64_t b = 0;  ///< always a * 3
  };
  // In shared memory, as remote teaching's joystick is between the DDS process and the control process.
  void* memory = ::mmap(nullptr, sizeof(LatestValue<Pair>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  REQUIRE(memory != MAP_FAILED);
  auto* latest = new (memory) LatestValue<Pair>();
  constexpr std::uint64_t kProducers = 30;
  constexpr std::uint64_t kPerProducer = 1'000'000'000;  // more than any of them can store before it is killed
  bool whole = true;
  bool growing = true;
  std::uint64_t last = 0;
  std::uint64_t taken = 0;
  std::uint64_t producers_seen = 0;  ///< producers whose values were taken before they were killed
  Pair value;
  const auto take_for = [&](std::chrono::microseconds duration) {
    const auto end = std::chrono::steady_clock::now() + duration;
    while (std::chrono::steady_clock::now() < end) {
      if (!latest->take(value)) continue;
      whole = whole && value.b == value.a * 3;
      growing = growing && value.a > last;
      last = value.a;
      ++taken;
    }
  };
  for (std::uint64_t producer = 1; producer <= kProducers; ++producer) {
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      // Each producer's values are above the one before's, so "growing" holds across them.
      for (std::uint64_t i = producer * kPerProducer; i < (producer + 1) * kPerProducer; ++i) latest->store({i, i * 3});
      ::_exit(0);
    }
    // Once it is storing (a forked child under a sanitizer, on a loaded machine, can take milliseconds to start),
    // killed at a different point each time.
    const auto started_by = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (last < producer * kPerProducer && std::chrono::steady_clock::now() < started_by) {
      take_for(std::chrono::microseconds(100));
    }
    if (last >= producer * kPerProducer) ++producers_seen;
    take_for(std::chrono::microseconds(300 + 97 * producer));
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    take_for(std::chrono::microseconds(100));
  }
  // The last producer's last value, stored before it died, is still there to take (or was taken).
  latest->store({~0ULL / 4, (~0ULL / 4) * 3});
  take_for(std::chrono::microseconds(100));
  ::munmap(memory, sizeof(LatestValue<Pair>));
  CHECK(whole);
  CHECK(growing);
  CHECK(last == ~0ULL / 4);
  CHECK(producers_seen == kProducers);
  CHECK(taken > kProducers);
}
