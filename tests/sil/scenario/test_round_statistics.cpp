// The rules that end the teaching and say after how many rounds no correction was needed
// (sim/runner/round_statistics.hpp), on hand-made rounds.

#include <catch2/catch.hpp>

#include <vector>

#include "sim/runner/round_statistics.hpp"

using leash::sim::RoundReport;

namespace {

RoundReport round(const char* object, std::uint32_t corrections, bool completed = true) {
  RoundReport result;
  result.object = object;
  result.corrections = corrections;
  result.completed = completed;
  return result;
}

}  // namespace

TEST_CASE("teaching is complete once every object kind's last rounds needed no correction") {
  using leash::sim::teaching_complete;
  CHECK_FALSE(teaching_complete({}, 2));
  std::vector<RoundReport> rounds{round("small", 3), round("big", 1), round("small", 0), round("big", 0)};
  CHECK_FALSE(teaching_complete(rounds, 2));  // one clean round of each
  rounds.push_back(round("small", 0));
  CHECK_FALSE(teaching_complete(rounds, 2));  // big has one only
  rounds.push_back(round("big", 0));
  CHECK(teaching_complete(rounds, 2));
  rounds.push_back(round("big", 0, false));  // a round not completed is not clean
  CHECK_FALSE(teaching_complete(rounds, 2));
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
