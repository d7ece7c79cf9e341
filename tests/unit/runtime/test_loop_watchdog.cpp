// The watchdog against a real thread: a loop that keeps kicking it is never stopped; a loop made to stall is, once
// per stall. The reaction time is printed (it is the 200 ms goal); the assertion on it is only a sanity
// bound, loose enough for a shared machine.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "host/runtime/loop_watchdog.hpp"

using namespace leash::runtime;
using namespace std::chrono_literals;

TEST_CASE("the watchdog stops the motors when the control loop stalls, once per stall, and never while it runs") {
  std::atomic<int> stops{0};
  LoopWatchdog watchdog([&stops] { ++stops; });
  // A loop at 20 Hz for 0.6 s: kicked every 50 ms, never stopped.
  for (int step = 0; step < 12; ++step) {
    watchdog.kick();
    std::this_thread::sleep_for(50ms);
  }
  CHECK(stops.load() == 0);

  // The loop stalls for 0.5 s: one stop, however long the stall lasts.
  watchdog.kick();
  std::this_thread::sleep_for(500ms);
  CHECK(stops.load() == 1);
  CHECK(watchdog.stops() == 1);
  std::printf("watchdog reaction to a stalled loop: %.0f ms after the last step (goal 200 ms)\n",
              watchdog.last_reaction_s() * 1e3);
  CHECK(watchdog.last_reaction_s() >= 0.15);
  CHECK(watchdog.last_reaction_s() < 1.0);

  // It runs again, then stalls again: a second stop.
  for (int step = 0; step < 6; ++step) {
    watchdog.kick();
    std::this_thread::sleep_for(50ms);
  }
  CHECK(stops.load() == 1);
  std::this_thread::sleep_for(400ms);
  CHECK(stops.load() == 2);
}
