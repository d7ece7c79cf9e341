#pragma once
// What a SIL run's rounds add up to: when the teaching is over, after how many rounds no correction was needed,
// and the sums of their counts. The runner and the report both ask; neither owns the rules.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/runner/sil_scenario.hpp"

namespace leash::sim {

/// Teaching ends when the last `clean_rounds` rounds of every object kind seen were completed without a correction,
/// and so was the last round of every situation seen: an object kind with a count of occasional blocks standing.
/// In a world with occasional blocks, every object kind seen must also have been seen both with none of them
/// standing and with one or more. A teacher does not end on clean rounds that all happened to be without the
/// obstacle: the robot has not shown yet that it goes around it (docs/experiment-log.md, 2026-12-25).
bool teaching_complete(const std::vector<RoundReport>& rounds, int clean_rounds, bool world_has_occasional_blocks);
/// The same for `scenario`'s rounds, its world saying whether it has occasional blocks.
bool teaching_complete(const SilScenario& scenario, const std::vector<RoundReport>& rounds, int clean_rounds);

/// Rounds of one object kind ("none", "small", "big") after which none needed a correction: the count of that
/// kind's rounds up to and including its last corrected one (0: never corrected). nullopt when the kind's last
/// round still needed a correction, or when there is no round of that kind.
std::optional<int> correction_free_after(const std::vector<RoundReport>& rounds, const std::string& object);

/// Sums one count of the rounds (e.g. &RoundReport::corrections).
std::uint32_t total(const std::vector<RoundReport>& rounds, std::uint32_t RoundReport::*count);

}  // namespace leash::sim
