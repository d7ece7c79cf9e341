// The control loop's timer: slots on an absolute grid, a step that runs past slots has them counted as overruns
// and skipped (never made up with a burst), and the wake-to-wake periods are kept for the report.
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include "host/runtime/loop_timer.hpp"

using leash::runtime::LoopTimer;

TEST_CASE("Slots a long step ran past are counted as overruns and skipped") {
  LoopTimer timer(0.05);
  timer.start();
  // Past the slots at 50 and 100 ms, and 30 ms short of the one at 150 ms.
  std::this_thread::sleep_for(std::chrono::milliseconds(120));
  const auto before = std::chrono::steady_clock::now();
  REQUIRE(timer.wait_next());
  const double slept_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
  CHECK(timer.overruns() == 2);
  // It waited for the 150 ms slot rather than running the skipped ones at once.
  CHECK(slept_s > 0.005);
  CHECK(timer.wakes() == 1);
}

TEST_CASE("Periods are measured wake to wake, and none before the second wake") {
  LoopTimer timer(0.02, 4);
  timer.start();
  REQUIRE(timer.wait_next());
  CHECK(timer.statistics().samples == 0);
  for (int i = 0; i < 6; ++i) REQUIRE(timer.wait_next());
  const auto statistics = timer.statistics();
  CHECK(statistics.samples == 4);  // the ring keeps the last four
  CHECK(statistics.min_s > 0.0);
  CHECK(statistics.min_s <= statistics.median_s);
  CHECK(statistics.median_s <= statistics.p99_s);
  CHECK(statistics.p99_s <= statistics.max_s);
  CHECK(timer.wakes() == 7);
}
