#pragma once
// The two files a SIL run writes (docs/sil.md): result.json, the numbers (learning curve per object size, the
// round after which no correction was needed, counts, speed), and run-data.json, what host/plots/leash_plot.py
// draws the paper's figures from (docs/figures.md).

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/runner/probes.hpp"
#include "sim/runner/round_statistics.hpp"
#include "sim/runner/sil_scenario.hpp"

namespace leash::sim {

struct RunSummary {
  ScenarioKind kind = ScenarioKind::pick_and_place;
  std::uint64_t seed = 1;
  std::string world_file;
  std::string model;  ///< the model description (firmware/control/model_description.hpp)
  std::string teacher = "scripted";  ///< "scripted" or "varied" (HeadingTeacherParameters::variability set)
  std::vector<RoundReport> learning;
  bool taught = false;  ///< the teaching ended by teaching_complete() (round_statistics.hpp), not by the round limit
  std::vector<ExcursionReport> excursions;  ///< after the first teaching, if any (excursion.hpp)
  std::vector<RoundReport> reproduction;
  double wall_time_s = 0.0;
};

/// "open", "small" or "big": a gripper state as result.json, run-data.json and the terminal name it.
const char* to_string(GripperWidthClass gripper);

/// `basins` (nullptr: not traced) adds each gripper state's basin coverage and the overall one.
nlohmann::json result_json(const RunSummary& summary, const SilScenario& scenario, const BasinMaps* basins);

nlohmann::json run_data_json(const SilScenario& scenario, const RunSummary& summary, const BasinMaps* basins,
                             const PlaceField* place_field);

/// Writes `document` to `path` (pretty-printed); false with `error` set when the file cannot be written.
bool write_json(const std::string& path, const nlohmann::json& document, std::string& error);

}  // namespace leash::sim
