#include "sim/runner/run_report.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>

namespace leash::sim {

namespace {

nlohmann::json round_json(const RoundReport& round) {
  return {{"round", round.round},           {"object", round.object},
          {"corrections", round.corrections}, {"collisions", round.collisions},
          {"completed", round.completed},   {"place_cells", round.place_cells},
          {"contexts", round.contexts},     {"sim_time_s", round.sim_time_s},
          {"occasional_blocks_present", round.occasional_blocks_present}};
}

std::vector<RoundReport> all_rounds(const RunSummary& summary) {
  std::vector<RoundReport> rounds = summary.learning;
  rounds.insert(rounds.end(), summary.reproduction.begin(), summary.reproduction.end());
  return rounds;
}

nlohmann::json optional_json(const std::optional<int>& value) { return value ? nlohmann::json(*value) : nlohmann::json(); }

std::size_t contexts_changing_winner(const SilScenario& scenario) {
  std::size_t count = 0;
  for (const ContextRecord& context : scenario.contexts()) count += context.changed_winner_steps > 0 ? 1U : 0U;
  return count;
}

/// How the teacher's corrections started, over the whole run: with which situation the model met them.
nlohmann::json correction_starts_json(const SilScenario& scenario) {
  std::size_t no_context = 0;
  std::size_t no_winner = 0;
  for (const CorrectionRecord& correction : scenario.corrections()) {
    no_context += correction.active_context == kNone ? 1U : 0U;
    no_winner += correction.winner == kNone ? 1U : 0U;
  }
  return {{"total", scenario.corrections().size()}, {"no_context", no_context}, {"no_winner", no_winner}};
}

/// The contexts whose inhibition changed the winner in reproduction, with what they encode and where they were
/// recruited: the paper's Fig. 5 asks which contexts still influence the behaviour once the task is learned.
nlohmann::json winner_changing_contexts_json(const SilScenario& scenario) {
  const auto& layer = scenario.simulation().controller().navigator().network().contexts;
  const WorldDescription& world = scenario.simulation().world();
  nlohmann::json contexts = nlohmann::json::array();
  for (std::size_t j = 0; j < scenario.contexts().size() && j < layer.size(); ++j) {
    const ContextRecord& context = scenario.contexts()[j];
    if (context.changed_winner_steps == 0) continue;
    const FloorPoint& at = context.recruited_at;
    const float wall_distance_m =
        std::min({at.x_m, world.room_width_m - at.x_m, at.y_m, world.room_depth_m - at.y_m});
    contexts.push_back({{"index", j},
                        {"x_m", at.x_m},
                        {"y_m", at.y_m},
                        {"wall_distance_m", wall_distance_m},
                        {"obstacle_ahead", layer.encodes_obstacle(j)},
                        {"gripper", to_string(layer.encoded_gripper(j))},
                        {"changed_winner_steps", context.changed_winner_steps}});
  }
  return contexts;
}

nlohmann::json points_json(const std::vector<FloorPoint>& points) {
  nlohmann::json array = nlohmann::json::array();
  for (const FloorPoint& point : points) array.push_back({point.x_m, point.y_m});
  return array;
}

nlohmann::json share_json(const BasinCoverage& coverage) {
  return coverage.share ? nlohmann::json(*coverage.share) : nlohmann::json();
}

nlohmann::json coverage_json(const BasinCoverage& coverage) {
  return {{"reached", coverage.reached}, {"starts", coverage.starts}, {"share", share_json(coverage)}};
}

/// result.json's basin coverage: per gripper state its target block and counts, and the three together.
nlohmann::json basin_coverage_json(const BasinMaps& basins) {
  nlohmann::json coverage = nlohmann::json::object();
  for (std::size_t state = 0; state < basins.size(); ++state) {
    const char* name = to_string(static_cast<GripperWidthClass>(state));
    coverage[name] = coverage_json(basin_coverage(basins[state]));
    coverage[name]["target_block"] = basins[state].target_block;
  }
  coverage["overall"] = coverage_json(basin_coverage(basins));
  return coverage;
}

nlohmann::json basins_json(const BasinMaps& basins) {
  nlohmann::json maps = nlohmann::json::object();
  for (std::size_t state = 0; state < basins.size(); ++state) {
    nlohmann::json trajectories = nlohmann::json::array();
    for (const BasinTrajectory& trajectory : basins[state].trajectories) {
      trajectories.push_back({{"points", points_json(trajectory.points)},
                              {"first_block", trajectory.first_block},
                              {"reached_target", trajectory.reached_target}});
    }
    maps[to_string(static_cast<GripperWidthClass>(state))] = {
        {"target_block", basins[state].target_block},
        {"coverage", share_json(basin_coverage(basins[state]))},
        {"trajectories", trajectories}};
  }
  return maps;
}

nlohmann::json excursions_json(const std::vector<ExcursionReport>& excursions) {
  std::uint32_t corrections = 0;
  std::size_t arrived = 0;
  for (const ExcursionReport& excursion : excursions) {
    corrections += excursion.corrections;
    arrived += excursion.arrived ? 1U : 0U;
  }
  return {{"count", excursions.size()}, {"arrived", arrived}, {"corrections", corrections}};
}

}  // namespace

const char* to_string(GripperWidthClass gripper) {
  switch (gripper) {
    case GripperWidthClass::open: return "open";
    case GripperWidthClass::small_object: return "small";
    case GripperWidthClass::big_object: return "big";
  }
  return "unknown";
}

nlohmann::json result_json(const RunSummary& summary, const SilScenario& scenario, const BasinMaps* basins) {
  const std::vector<RoundReport> rounds = all_rounds(summary);
  const std::vector<std::string> objects =
      summary.kind == ScenarioKind::circuit ? std::vector<std::string>{"none"} : std::vector<std::string>{"small", "big"};
  nlohmann::json curve = nlohmann::json::object();
  nlohmann::json free_after = nlohmann::json::object();
  for (const std::string& object : objects) {
    nlohmann::json corrections = nlohmann::json::array();
    for (const RoundReport& round : rounds) {
      if (round.object == object) corrections.push_back(round.corrections);
    }
    curve[object] = corrections;
    free_after[object] = optional_json(correction_free_after(rounds, object));
  }
  const auto& network = scenario.simulation().controller().navigator().network();
  const double sim_time_s = scenario.simulation().time_s();
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(scenario.trajectory_hash()));
  nlohmann::json rounds_json = nlohmann::json::array();
  for (const RoundReport& round : rounds) rounds_json.push_back(round_json(round));
  return {{"scenario", to_string(summary.kind)},
          {"seed", summary.seed},
          {"world", summary.world_file},
          {"model", summary.model},
          {"teacher", summary.teacher},
          {"learning_rounds", summary.learning.size()},
          {"taught", summary.taught},
          {"learning_curve", curve},
          {"correction_free_after_rounds", free_after},
          {"reproduction",
           {{"rounds", summary.reproduction.size()},
            {"corrections", total(summary.reproduction, &RoundReport::corrections)},
            {"collisions", total(summary.reproduction, &RoundReport::collisions)}}},
          {"teaching_collisions", total(summary.learning, &RoundReport::collisions)},
          {"excursions", excursions_json(summary.excursions)},
          {"basin_coverage", basins != nullptr ? basin_coverage_json(*basins) : nlohmann::json()},
          {"place_cells", network.place_cells.size()},
          {"contexts", network.contexts.size()},
          {"landmark_prototypes", network.landmarks.size()},
          {"contexts_changing_winner", contexts_changing_winner(scenario)},
          {"winner_changing_contexts", winner_changing_contexts_json(scenario)},
          {"correction_starts", correction_starts_json(scenario)},
          {"corrections_total", scenario.teacher().corrections()},
          {"sim_time_s", sim_time_s},
          {"wall_time_s", summary.wall_time_s},
          {"real_time_factor", summary.wall_time_s > 0.0 ? sim_time_s / summary.wall_time_s : 0.0},
          {"trajectory_hash", hash},
          {"rounds", rounds_json}};
}

nlohmann::json run_data_json(const SilScenario& scenario, const RunSummary& summary, const BasinMaps* basins,
                             const PlaceField* place_field) {
  const WorldDescription& world = scenario.simulation().world();
  nlohmann::json blocks = nlohmann::json::array();
  for (const Block& block : world.blocks) {
    blocks.push_back({{"name", block.name}, {"x_m", block.x_m}, {"y_m", block.y_m}, {"size_x_m", block.size_x_m},
                      {"size_y_m", block.size_y_m}, {"yaw_rad", block.yaw_rad},
                      {"colour", {block.colour.red, block.colour.green, block.colour.blue}}});
  }
  const auto& network = scenario.simulation().controller().navigator().network();
  nlohmann::json place_cells = nlohmann::json::array();
  // Cells and contexts of a loaded memory have no recruitment pose: they are left out, their indices kept.
  auto recorded_cell = [&](int cell) {
    return cell != kNone && static_cast<std::size_t>(cell) < scenario.place_cells().size() &&
           static_cast<std::size_t>(cell) < network.place_cells.size() &&
           !scenario.place_cells()[static_cast<std::size_t>(cell)].loaded;
  };
  for (std::size_t i = 0; i < scenario.place_cells().size() && i < network.place_cells.size(); ++i) {
    if (scenario.place_cells()[i].loaded) continue;
    const PlaceCellRecord& cell = scenario.place_cells()[i];
    place_cells.push_back({{"index", i}, {"x_m", cell.recruited_at.x_m}, {"y_m", cell.recruited_at.y_m},
                           {"orientation_rad", network.couples.orientation_rad(i)},
                           {"copy_of", cell.copy_of == kNone ? nlohmann::json() : nlohmann::json(cell.copy_of)},
                           {"gripper", to_string(cell.gripper)}});
  }
  nlohmann::json contexts = nlohmann::json::array();
  for (std::size_t j = 0; j < scenario.contexts().size(); ++j) {
    const ContextRecord& context = scenario.contexts()[j];
    if (context.loaded) continue;
    const bool known_cell = recorded_cell(context.place_cell);
    contexts.push_back({{"index", j}, {"x_m", context.recruited_at.x_m}, {"y_m", context.recruited_at.y_m},
                        {"place_cell", known_cell ? context.place_cell : -1},
                        {"inhibits", network.inhibition.inhibited_count(j)},
                        {"obstacle_ahead", j < network.contexts.size() && network.contexts.encodes_obstacle(j)},
                        {"changed_winner_steps", context.changed_winner_steps}});
  }
  nlohmann::json corrections = nlohmann::json::array();
  for (const CorrectionRecord& correction : scenario.corrections()) {
    corrections.push_back({{"round", correction.round},
                           {"x_m", correction.pose.x_m},
                           {"y_m", correction.pose.y_m},
                           {"heading_rad", correction.pose.heading_rad},
                           {"object", correction.object},
                           {"phase", correction.phase},
                           {"raw_winner", correction.raw_winner},
                           {"winner", correction.winner},
                           {"active_context", correction.active_context}});
  }
  nlohmann::json data = {
      {"scenario", to_string(summary.kind)},
      {"seed", summary.seed},
      {"world", {{"room_width_m", world.room_width_m}, {"room_depth_m", world.room_depth_m}, {"blocks", blocks}}},
      {"place_cells", place_cells},
      {"contexts", contexts},
      {"corrections", corrections},
      {"trajectories",
       {{"learning", points_json(scenario.learning_trajectory())},
        {"reproduction", points_json(scenario.reproduction_trajectory())}}}};
  if (basins != nullptr) data["basins"] = basins_json(*basins);
  if (place_field != nullptr && place_field->cell != kNone) {
    data["place_field"] = {{"cell", place_field->cell},
                           {"distance_m", place_field->distance_m},
                           {"activity", place_field->activity},
                           {"half_max_radius_m", place_field->half_max_radius_m}};
  }
  return data;
}

bool write_json(const std::string& path, const nlohmann::json& document, std::string& error) {
  std::ofstream file(path);
  if (!file) {
    error = "cannot open " + path + " for writing";
    return false;
  }
  file << document.dump(2) << '\n';
  if (!file) {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace leash::sim
