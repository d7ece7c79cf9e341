// The triple buffer between Cyclone's listener thread and the control loop (host/telemetry/latest_value.hpp).

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdint>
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
