#include "sim/runner/round_statistics.hpp"

#include <map>
#include <utility>

namespace leash::sim {

std::uint32_t total(const std::vector<RoundReport>& rounds, std::uint32_t RoundReport::*count) {
  std::uint32_t sum = 0;
  for (const RoundReport& round : rounds) sum += round.*count;
  return sum;
}

bool teaching_complete(const std::vector<RoundReport>& rounds, int clean_rounds, bool world_has_occasional_blocks) {
  std::map<std::string, int> clean_tail;
  std::map<std::string, std::pair<bool, bool>> seen_without_and_with_blocks;
  std::map<std::pair<std::string, std::uint32_t>, bool> situation_last_clean;
  for (const RoundReport& round : rounds) {
    const bool clean = round.completed && round.corrections == 0;
    int& tail = clean_tail[round.object];
    tail = clean ? tail + 1 : 0;
    auto& [seen_without, seen_with] = seen_without_and_with_blocks[round.object];
    (round.occasional_blocks_present == 0 ? seen_without : seen_with) = true;
    situation_last_clean[{round.object, round.occasional_blocks_present}] = clean;
  }
  if (clean_tail.empty()) return false;
  for (const auto& [object, tail] : clean_tail) {
    if (tail < clean_rounds) return false;
    const auto [seen_without, seen_with] = seen_without_and_with_blocks[object];
    if (world_has_occasional_blocks && !(seen_without && seen_with)) return false;
  }
  for (const auto& [situation, clean] : situation_last_clean) {
    if (!clean) return false;
  }
  return true;
}

bool teaching_complete(const SilScenario& scenario, const std::vector<RoundReport>& rounds, int clean_rounds) {
  return teaching_complete(rounds, clean_rounds, scenario.simulation().world().has_occasional_blocks());
}

std::optional<int> correction_free_after(const std::vector<RoundReport>& rounds, const std::string& object) {
  int seen = 0;
  int last_corrected = 0;
  bool last_needed_correction = false;
  for (const RoundReport& round : rounds) {
    if (round.object != object) continue;
    ++seen;
    last_needed_correction = round.corrections > 0 || !round.completed;
    if (last_needed_correction) last_corrected = seen;
  }
  if (seen == 0 || last_needed_correction) return std::nullopt;
  return last_corrected;
}

}  // namespace leash::sim
