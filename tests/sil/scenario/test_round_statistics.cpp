// The rules that end the teaching and say after how many rounds no correction was needed
// (sim/runner/round_statistics.hpp), on hand-made rounds.

#include <catch2/catch.hpp>

#include <vector>

#include "sim/runner/round_statistics.hpp"

using leash::sim::RoundReport;

namespace {

RoundReport round(const char* object, std::uint32_t corrections, bool completed = true,
                  std::uint32_t occasional_blocks_present = 0) {
  RoundReport result;
  result.object = object;
  result.corrections = corrections;
  result.completed = completed;
  result.occasional_blocks_present = occasional_blocks_present;
  return result;
}

}  // namespace

TEST_CASE("teaching is complete once every object kind's last rounds needed no correction") {
  using leash::sim::teaching_complete;
  constexpr bool kNoOccasionalBlocks = false;
  CHECK_FALSE(teaching_complete({}, 2, kNoOccasionalBlocks));
  std::vector<RoundReport> rounds{round("small", 3), round("big", 1), round("small", 0), round("big", 0)};
  CHECK_FALSE(teaching_complete(rounds, 2, kNoOccasionalBlocks));  // one clean round of each
  rounds.push_back(round("small", 0));
  CHECK_FALSE(teaching_complete(rounds, 2, kNoOccasionalBlocks));  // big has one only
  rounds.push_back(round("big", 0));
  CHECK(teaching_complete(rounds, 2, kNoOccasionalBlocks));
  rounds.push_back(round("big", 0, false));  // a round not completed is not clean
  CHECK_FALSE(teaching_complete(rounds, 2, kNoOccasionalBlocks));
}

TEST_CASE("teaching is not complete while the last round with the obstacle in the room still needed a correction") {
  using leash::sim::teaching_complete;
  constexpr bool kOccasionalBlocks = true;
  // The big object's last two rounds are clean, but both without the obstacle; its last round with it was not.
  std::vector<RoundReport> rounds{round("small", 0), round("big", 2, true, 1), round("small", 0, true, 1),
                                  round("big", 0),   round("small", 0),        round("big", 0)};
  CHECK_FALSE(teaching_complete(rounds, 2, kOccasionalBlocks));
  rounds.push_back(round("small", 0));
  rounds.push_back(round("big", 0, true, 1));  // around the obstacle without a correction
  CHECK(teaching_complete(rounds, 2, kOccasionalBlocks));
  // A clean round with the obstacle does not stand for one without it.
  const std::vector<RoundReport> obstacle_only{round("small", 0), round("big", 1), round("small", 0, true, 1),
                                               round("big", 0, true, 1), round("small", 0), round("big", 0, true, 1)};
  CHECK_FALSE(teaching_complete(obstacle_only, 2, kOccasionalBlocks));
}

TEST_CASE("in a world with an occasional block, teaching waits until each object kind has met it and not met it") {
  using leash::sim::teaching_complete;
  // Clean rounds of both kinds, but the big object never with the obstacle standing.
  std::vector<RoundReport> rounds{round("small", 2), round("big", 1), round("small", 0, true, 1),
                                  round("big", 0),   round("small", 0), round("big", 0)};
  CHECK(teaching_complete(rounds, 2, false));  // a world without one: nothing more to show
  CHECK_FALSE(teaching_complete(rounds, 2, true));
  rounds.push_back(round("small", 0));
  rounds.push_back(round("big", 0, true, 1));
  CHECK(teaching_complete(rounds, 2, true));
}

TEST_CASE("correction-free after counts a kind's rounds up to its last corrected one") {
  using leash::sim::correction_free_after;
  const std::vector<RoundReport> rounds{round("small", 2), round("big", 0), round("small", 1), round("small", 0),
                                        round("big", 4), round("small", 0), round("big", 1)};
  CHECK(correction_free_after(rounds, "small") == 2);
  CHECK_FALSE(correction_free_after(rounds, "big").has_value());  // its last round still needed one
  CHECK_FALSE(correction_free_after(rounds, "none").has_value());  // no round of that kind
  CHECK(correction_free_after({round("none", 0), round("none", 0)}, "none") == 0);
  CHECK(leash::sim::total(rounds, &RoundReport::corrections) == 8);
}
