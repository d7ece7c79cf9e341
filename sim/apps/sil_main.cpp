// leash_sil: runs a software-in-the-loop scenario on the Bullet virtual platform and writes its results.
//
//   leash_sil --scenario pick-and-place --world sim/worlds/fig4.yaml --seed 1 --out out/sil
//
// Teaches the scenario until every object size has gone two rounds without a correction (or --max-rounds),
// reproduces it for --reproduce rounds, then writes out/result.json and out/run-data.json (plot it with
// host/plots/leash_plot.py), with the attraction basins (--basins) and a place-field measurement (--place-field).
// --model leash|paper[+switch|-switch...] picks the model: ours, the paper's Sec. II as written, or a mix by named
// switches (firmware/control/model_description.hpp, docs/model.md); --model-switches lists them.
// --teacher scripted|varied: the scripted teacher (0.6 rad, 1 s), or one drawing each correction's threshold and
// reaction time from a human's ranges, its hand trembling a little, from the run's seed (docs/sil.md).
// --excursions N: once taught, N excursions per gripper state (sim/runner/excursion.hpp), then the task is taught
// again until clean.
// --telemetry publishes every control step and the learning events over DDS (--domain-id, --dds-config;
// docs/telemetry.md); faster than real time it waits for the publisher rather than drop a sample, and
// --wait-for-subscribers S lets a recorder started beside it join before the first step.
// --load-memory FILE starts from a saved memory, --save-memory FILE saves it when the run ends (sim/apps/sil_memory.hpp,
// docs/deploy.md).
// Exit code: 0 learned and reproduced without a correction, 1 not, 2 bad arguments or world file, 3 the
// --load-memory file does not load, 4 the memory could not be saved.

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "host/config/model_description_text.hpp"
#include "sim/apps/sil_memory.hpp"
#include "sim/apps/sil_telemetry.hpp"
#include "sim/devices/sim_compass.hpp"
#include "sim/devices/sim_wheel_motors.hpp"
#include "sim/runner/probes.hpp"
#include "sim/runner/round_statistics.hpp"
#include "sim/runner/run_report.hpp"
#include "sim/runner/sil_scenario.hpp"
#include "sim/world/world_file.hpp"

namespace {

using namespace leash::sim;

struct Options {
  std::string scenario = "pick-and-place";
  std::string world = "sim/worlds/fig4.yaml";
  std::string model = "leash";
  bool list_model_switches = false;
  std::string teacher = "scripted";
  float teacher_block_overshoot_rad = PickAndPlaceParameters{}.into_block_overshoot_rad;
  std::uint64_t seed = 1;
  float circuit_radius_m = 1.2F;
  float cruise_speed_mps = leash::HeadingControlParameters{}.cruise_speed_mps;
  bool full_rate_turn_around = leash::HeadingControlParameters{}.full_rate_turn_around;
  float steering_blend = leash::NavigatorParameters{}.steering_blend;
  float steering_window_rad = leash::NavigatorParameters{}.steering_window_rad;
  float place_recruitment_floor = leash::NavigatorParameters{}.place_recruitment_floor;
  float compass_noise_rad = leash::sim::SimCompassParameters{}.noise_sigma_rad;
  float odometry_scale_sigma = leash::sim::SimWheelMotorsParameters{}.odometry_scale_sigma;
  float heading_time_constant_s = leash::HeadingEstimatorParameters{}.compass_time_constant_s;
  std::string out = "out/sil";
  int max_rounds = 80;
  int clean_rounds = 2;
  int reproduce = 20;
  int excursions = 0;
  bool realtime = false;
  bool basins = false;
  bool place_field = false;
  std::string trace;
  bool telemetry = false;
  leash::telemetry::ParticipantParameters dds;
  double wait_for_subscribers_s = 0.0;
  SilMemoryOptions memory;
};

void print_round(const char* phase, const RoundReport& round) {
  std::printf("%-12s round %3d  object %-5s  corrections %3u  collisions %2u  %-9s  place cells %3zu  contexts %3zu  "
              "sim time %8.1f s\n",
              phase, round.round, round.object.c_str(), round.corrections, round.collisions,
              round.completed ? "" : "TIMEOUT", round.place_cells, round.contexts, round.sim_time_s);
  std::fflush(stdout);
}

void print_excursion(const ExcursionReport& excursion) {
  std::printf("excursion    from (%.2f, %.2f)  gripper %-5s  corrections %3u  %-9s  sim time %6.1f s\n",
              excursion.start.x_m, excursion.start.y_m, to_string(excursion.gripper),
              excursion.corrections, excursion.arrived ? "" : "TIMEOUT", excursion.sim_time_s);
  std::fflush(stdout);
}

/// Per gripper state, how many of the grid's starts first reached the block the task wants there.
void print_basin_coverage(const BasinMaps& basins) {
  for (std::size_t state = 0; state < basins.size(); ++state) {
    if (basins[state].target_block.empty()) continue;
    const BasinCoverage coverage = basin_coverage(basins[state]);
    std::printf("basin %-5s -> %s: %zu of %zu starts\n", to_string(static_cast<leash::GripperWidthClass>(state)),
                basins[state].target_block.c_str(),
                coverage.reached, coverage.starts);
  }
  if (const BasinCoverage overall = basin_coverage(basins); overall.share) {
    std::printf("basin coverage: %.0f %% of the starts reach the right block first\n", 100.0F * *overall.share);
  }
}

/// The place cell recruited farthest from walls and blocks: its field is not cut by the room.
int open_space_cell(const SilScenario& scenario) {
  const WorldDescription& world = scenario.simulation().world();
  int best = leash::kNone;
  float best_clearance_m = 0.0F;
  for (std::size_t i = 0; i < scenario.place_cells().size(); ++i) {
    if (scenario.place_cells()[i].loaded) continue;
    const Pose2D& at = scenario.place_cells()[i].recruited_at;
    float clearance_m = std::min({at.x_m, at.y_m, world.room_width_m - at.x_m, world.room_depth_m - at.y_m});
    for (const Block& block : world.blocks) clearance_m = std::min(clearance_m, std::hypot(block.x_m - at.x_m, block.y_m - at.y_m));
    if (clearance_m > best_clearance_m) {
      best_clearance_m = clearance_m;
      best = static_cast<int>(i);
    }
  }
  return best;
}

void add_options(CLI::App& app, Options& options) {
  app.add_option("--scenario", options.scenario, "circuit or pick-and-place")
      ->check(CLI::IsMember({"circuit", "pick-and-place"}));
  app.add_option("--world", options.world, "world file (YAML, docs/world-format.md)");
  app.add_option("--radius-m", options.circuit_radius_m,
                 "the circuit's radius around the room's centre, as leash_sim_bridge's --radius-m (default 1.2)")
      ->check(CLI::Range(0.2F, 2.5F));
  app.add_option("--seed", options.seed, "seed of every random stream");
  app.add_option("--cruise-speed-mps", options.cruise_speed_mps,
                 "the robot's forward speed with nothing ahead, as the runtime's controller.cruise_speed_mps")
      ->check(CLI::Range(0.02F, 0.5F));
  app.add_option("--full-rate-turn-around", options.full_rate_turn_around,
                 "facing more than a quarter turn away, turn on the spot, at the clip where the sin law slows (default "
                 "true), as the runtime's controller.full_rate_turn_around");
  app.add_option("--steering-blend", options.steering_blend,
                 "steer by the couples within this much PC^I of the winner (0: the winner alone, as --model paper or "
                 "-steering_by_nearby_couples), as the runtime's controller.steering_blend")
      ->check(CLI::Range(0.0F, 1.0F));
  app.add_option("--steering-window-rad", options.steering_window_rad,
                 "with --steering-blend, only the couples whose orientation is within this of the winner's, as the "
                 "runtime's controller.steering_window_rad")
      ->check(CLI::Range(0.0F, 3.1415927F));
  app.add_option("--place-recruitment-floor", options.place_recruitment_floor,
                 "during a correction, recruit a place cell when none is this active, as the runtime's "
                 "controller.place_recruitment_floor")
      ->check(CLI::Range(0.0F, 1.0F));
  app.add_option("--compass-noise-rad", options.compass_noise_rad,
                 "standard deviation of the compass's noise on each read (default 1 degree)")
      ->check(CLI::Range(0.0F, 0.5F));
  app.add_option("--odometry-scale-sigma", options.odometry_scale_sigma,
                 "standard deviation of each wheel encoder's scale error, drawn per seed (default 0.02)")
      ->check(CLI::Range(0.0F, 0.2F));
  app.add_option("--heading-time-constant-s", options.heading_time_constant_s,
                 "fuse odometry with the compass, pulled toward it with this time constant (default 1); 0: the "
                 "compass alone, as --model paper or -heading_estimate; as the runtime's "
                 "controller.heading_time_constant_s")
      ->check(CLI::Range(0.0F, 10.0F));
  app.add_option("--model", options.model,
                 "leash (ours) or paper (Sec. II as written), then +switch / -switch to turn one of ours on or off "
                 "(firmware/control/model_description.hpp, docs/model.md)")
      ->check([](const std::string& text) {
        std::string error;
        return leash::parse_model_description(text, error) ? std::string() : error;
      });
  app.add_flag("--model-switches", options.list_model_switches,
               "print each switch of --model, with what the paper has instead, and exit");
  app.add_option("--teacher", options.teacher,
                 "scripted (the same threshold and reaction time every correction) or varied (drawn per correction, "
                 "as a human's; docs/sil.md)")
      ->check(CLI::IsMember({"scripted", "varied"}));
  app.add_option("--teacher-block-overshoot-rad", options.teacher_block_overshoot_rad,
                 "pick-and-place: a correction that keeps the robot off a block goes this far past the way round "
                 "(default 0.35; 0: to the way round only; docs/sil.md)")
      ->check(CLI::Range(0.0F, 1.0F));
  app.add_option("--out", options.out, "folder for result.json and run-data.json");
  app.add_option("--max-rounds", options.max_rounds, "give up teaching after this many rounds")->check(CLI::PositiveNumber);
  app.add_option("--clean-rounds", options.clean_rounds,
                 "rounds in a row without correction, per object size, that end the teaching (and, in a world with "
                 "an occasional block, each object met with and without it, the last round of each clean)")
      ->check(CLI::PositiveNumber);
  app.add_option("--reproduce", options.reproduce, "rounds to reproduce after teaching")->check(CLI::NonNegativeNumber);
  app.add_option("--excursions", options.excursions,
                 "after the teaching, this many excursions per gripper state: the teacher sets the robot down away "
                 "from the routes and leads it to that state's block (sim/runner/excursion.hpp); then the task is "
                 "taught again until clean")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--realtime", options.realtime, "run at real time instead of as fast as possible");
  app.add_flag("--basins", options.basins, "trace the attraction basins (Fig. 7) after teaching");
  app.add_flag("--place-field", options.place_field, "measure one place cell's field after teaching");
  app.add_option("--trace", options.trace, "write every control step's teacher and model state to this CSV file");
  app.add_flag("--telemetry", options.telemetry, "publish every control step and the learning events over DDS (docs/telemetry.md)");
  app.add_option("--domain-id", options.dds.domain_id, "DDS domain id of --telemetry")->check(CLI::Range(0, 232));
  app.add_option("--dds-config", options.dds.config_file, "Cyclone DDS config file of --telemetry (host/telemetry/cyclonedds-loopback.xml: this machine only)")
      ->check(CLI::ExistingFile);
  app.add_option("--wait-for-subscribers", options.wait_for_subscribers_s,
                 "with --telemetry: wait up to S seconds for a subscriber on every topic before the run starts")
      ->check(CLI::NonNegativeNumber);
  add_memory_options(app, options.memory);
}

/// Everything a run keeps open while it runs.
struct Experiment {
  WorldDescription world;
  leash::ModelDescription model;
  SimulationParameters simulation;
  SilScenarioParameters parameters;
  std::unique_ptr<SilScenario> scenario;
  std::ofstream trace_file;
  std::unique_ptr<StepTrace> trace;
  std::unique_ptr<SilTelemetry> telemetry;
};

/// The world, the output folder, the scenario, its trace and its telemetry; false, with a line on stderr, when one
/// of them cannot be had.
bool set_up(const Options& options, Experiment& experiment) {
  const WorldLoad world = load_world_file(options.world);
  if (!world.ok()) {
    std::fprintf(stderr, "leash_sil: %s\n", world.describe().c_str());
    return false;
  }
  experiment.world = world.world();
  std::error_code error;
  std::filesystem::create_directories(options.out, error);
  if (error) {
    std::fprintf(stderr, "leash_sil: cannot create %s: %s\n", options.out.c_str(), error.message().c_str());
    return false;
  }

  experiment.simulation.devices.seed = options.seed;
  experiment.simulation.devices.compass.noise_sigma_rad = options.compass_noise_rad;
  experiment.simulation.devices.wheels.odometry_scale_sigma = options.odometry_scale_sigma;
  experiment.simulation.controller.heading_estimator.compass_time_constant_s = options.heading_time_constant_s;
  experiment.simulation.controller.navigator.steering_blend = options.steering_blend;
  experiment.simulation.controller.navigator.steering_window_rad = options.steering_window_rad;
  // After the options a switch implements, so that a switch turned off sets the paper's value over theirs.
  std::string model_error;
  experiment.model = *leash::parse_model_description(options.model, model_error);
  leash::apply_model_description(experiment.model, experiment.simulation.controller);
  experiment.simulation.controller.navigator.heading.cruise_speed_mps = options.cruise_speed_mps;
  experiment.simulation.controller.navigator.heading.full_rate_turn_around = options.full_rate_turn_around;
  experiment.simulation.controller.navigator.place_recruitment_floor = options.place_recruitment_floor;
  SilScenarioParameters& parameters = experiment.parameters;
  if (options.teacher == "varied") parameters.teacher.variability = TeacherVariability{.seed = options.seed};
  parameters.pick_and_place.into_block_overshoot_rad = options.teacher_block_overshoot_rad;
  parameters.kind = options.scenario == "circuit" ? ScenarioKind::circuit : ScenarioKind::pick_and_place;
  parameters.circuit.radius_m = options.circuit_radius_m;
  parameters.excursions.per_gripper_state = options.excursions;
  try {
    experiment.scenario = std::make_unique<SilScenario>(experiment.world, experiment.simulation, parameters);
  } catch (const std::exception& failure) {
    std::fprintf(stderr, "leash_sil: %s\n", failure.what());
    return false;
  }

  if (!options.trace.empty()) {
    experiment.trace_file.open(options.trace);
    if (!experiment.trace_file) {
      std::fprintf(stderr, "leash_sil: cannot open %s for writing\n", options.trace.c_str());
      return false;
    }
    experiment.trace = std::make_unique<StepTrace>(experiment.trace_file);
    experiment.scenario->set_trace(experiment.trace.get());
  }

  if (options.telemetry) {
    try {
      SilTelemetryParameters telemetry_parameters;
      telemetry_parameters.participant = options.dds;
      telemetry_parameters.lossless = !options.realtime;
      telemetry_parameters.wait_for_subscribers_s = options.wait_for_subscribers_s;
      experiment.telemetry = std::make_unique<SilTelemetry>(telemetry_parameters);
      if (options.wait_for_subscribers_s > 0.0 && !experiment.telemetry->subscribers_found()) {
        std::fprintf(stderr, "leash_sil: telemetry: no subscriber on every topic within %.1f s; running anyway\n",
                     options.wait_for_subscribers_s);
      }
    } catch (const std::exception& failure) {
      std::fprintf(stderr, "leash_sil: telemetry: %s\n", failure.what());
      return false;
    }
    experiment.scenario->set_step_observer(experiment.telemetry.get());
  }
  return true;
}

/// Teaching until it ends (and, with excursions, again after them), then the reproduction rounds.
RunSummary teach_and_reproduce(const Options& options, Experiment& experiment) {
  SilScenario& scenario = *experiment.scenario;
  RunSummary summary;
  summary.kind = experiment.parameters.kind;
  summary.seed = options.seed;
  summary.world_file = options.world;
  summary.model = leash::to_string(experiment.model);
  summary.teacher = options.teacher;
  const auto wall_start = std::chrono::steady_clock::now();
  auto pace = [&] {
    if (!options.realtime) return;
    std::this_thread::sleep_until(wall_start + std::chrono::duration<double>(scenario.simulation().time_s()));
  };

  // Teaching rounds until the ones since `first` end the teaching, or the round limit.
  auto teach = [&](std::size_t first) {
    auto since_first = [&] { return std::vector<RoundReport>(summary.learning.begin() + static_cast<long>(first),
                                                             summary.learning.end()); };
    while (static_cast<int>(summary.learning.size()) < options.max_rounds &&
           !teaching_complete(scenario, since_first(), options.clean_rounds)) {
      summary.learning.push_back(scenario.run_round());
      print_round("teaching", summary.learning.back());
      pace();
    }
    return teaching_complete(scenario, since_first(), options.clean_rounds);
  };
  summary.taught = teach(0);
  if (summary.taught && options.excursions > 0) {
    // From elsewhere (excursion.hpp), then the task again until it is clean once more.
    summary.excursions = scenario.run_excursions();
    for (const ExcursionReport& excursion : summary.excursions) print_excursion(excursion);
    summary.taught = teach(summary.learning.size());
  }
  scenario.start_reproduction();
  for (int round = 0; round < options.reproduce; ++round) {
    summary.reproduction.push_back(scenario.run_round());
    print_round("reproducing", summary.reproduction.back());
    pace();
  }
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (experiment.telemetry) {
    scenario.set_step_observer(nullptr);
    const leash::telemetry::PublisherStats sent = experiment.telemetry->counts();
    std::printf("telemetry: %llu samples and %llu events queued, %llu and %llu dropped (queue full)\n",
                static_cast<unsigned long long>(sent.streams_queued), static_cast<unsigned long long>(sent.events_queued),
                static_cast<unsigned long long>(sent.streams_dropped), static_cast<unsigned long long>(sent.events_dropped));
  }
  return summary;
}

/// The measurements on the taught network that the options ask for.
struct Probes {
  std::unique_ptr<BasinMaps> basins;
  std::unique_ptr<PlaceField> field;
};

Probes measure(const Options& options, const Experiment& experiment) {
  const SilScenario& scenario = *experiment.scenario;
  const auto& learned_network = scenario.simulation().controller().navigator().network();
  Probes probes;
  if (options.basins) {
    std::printf("tracing attraction basins...\n");
    BasinParameters basin_parameters;
    if (experiment.parameters.kind == ScenarioKind::circuit) {
      basin_parameters.target_blocks = {};
    } else {
      const PickAndPlaceParameters& task = experiment.parameters.pick_and_place;
      basin_parameters.target_blocks = {task.pick_block, task.small_drop_block, task.big_drop_block};
    }
    probes.basins = std::make_unique<BasinMaps>(
        trace_attraction_basins(experiment.world, experiment.simulation, learned_network, basin_parameters));
    print_basin_coverage(*probes.basins);
  }
  if (options.place_field) {
    const int cell = open_space_cell(scenario);
    if (cell != leash::kNone) {
      std::printf("measuring the place field of cell %d...\n", cell);
      const Pose2D& spot = scenario.place_cells()[static_cast<std::size_t>(cell)].recruited_at;
      probes.field = std::make_unique<PlaceField>(
          measure_place_field(experiment.world, experiment.simulation, learned_network, cell, spot));
      std::printf("place field of cell %d: half-maximum radius %.2f m\n", cell, probes.field->half_max_radius_m);
      for (std::size_t k = 0; k < probes.field->distance_m.size(); ++k) {
        std::printf("  %.2f m  %.3f\n", probes.field->distance_m[k], probes.field->activity[k]);
      }
    }
  }
  return probes;
}

/// Writes result.json and run-data.json and says whether the task was learned; the exit status.
int report(const Options& options, const Experiment& experiment, const RunSummary& summary, const Probes& probes) {
  const SilScenario& scenario = *experiment.scenario;
  const nlohmann::json result = result_json(summary, scenario, probes.basins.get());
  std::string failure;
  const std::string result_path = options.out + "/result.json";
  const std::string data_path = options.out + "/run-data.json";
  if (!write_json(result_path, result, failure) ||
      !write_json(data_path, run_data_json(scenario, summary, probes.basins.get(), probes.field.get()), failure)) {
    std::fprintf(stderr, "leash_sil: %s\n", failure.c_str());
    return 2;
  }
  const std::uint32_t reproduction_corrections = total(summary.reproduction, &RoundReport::corrections);
  // Learned means taught (clean rounds for every object size) and then reproduced without a correction; a robot
  // that met the teaching end but needed corrections in reproduction has not learned the task.
  const bool learned_task = summary.taught && reproduction_corrections == 0;
  std::printf("\n%s: %s %zu rounds, then %zu reproduction rounds with %u corrections\n",
              learned_task ? "LEARNED" : "NOT LEARNED", summary.taught ? "taught in" : "not taught after",
              summary.learning.size(), summary.reproduction.size(), reproduction_corrections);
  std::printf("correction-free after rounds: %s\n", result["correction_free_after_rounds"].dump().c_str());
  std::printf("collisions with walls or blocks: %u teaching, %u reproducing\n",
              total(summary.learning, &RoundReport::collisions), total(summary.reproduction, &RoundReport::collisions));
  std::printf("sim %.1f s in %.1f s wall: %.1fx real time\n", result["sim_time_s"].get<double>(), summary.wall_time_s,
              result["real_time_factor"].get<double>());
  std::printf("wrote %s and %s\n", result_path.c_str(), data_path.c_str());
  return learned_task ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"leash software-in-the-loop: teach a scenario on the Bullet virtual platform"};
  add_options(app, options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : 2;  // --help is 0; every refused argument is 2, as the header says
  }
  if (options.list_model_switches) {
    for (const leash::ModelSwitch& model_switch : leash::kModelSwitches) {
      std::printf("%s: %s\n", model_switch.name, model_switch.paper);
    }
    return 0;
  }
  Experiment experiment;
  if (!set_up(options, experiment)) return 2;
  if (!options.memory.load_file.empty()) {
    const std::string problem =
        load_sil_memory(options.memory.load_file, experiment.simulation.controller.navigator.network, *experiment.scenario);
    if (!problem.empty()) {
      std::fprintf(stderr, "leash_sil: %s\n", problem.c_str());
      return kExitMemoryLoad;
    }
    const auto& loaded = experiment.scenario->simulation().controller().navigator().network();
    std::printf("leash_sil: memory loaded from %s: %zu place cells, %zu contexts\n", options.memory.load_file.c_str(),
                loaded.place_cells.size(), loaded.contexts.size());
  }
  std::printf("leash_sil: %s in %s, seed %llu, model %s, teacher %s\n", options.scenario.c_str(),
              options.world.c_str(), static_cast<unsigned long long>(options.seed),
              leash::to_string(experiment.model).c_str(), options.teacher.c_str());
  const RunSummary summary = teach_and_reproduce(options, experiment);
  std::string save_problem;
  if (!options.memory.save_file.empty()) {
    save_problem = save_sil_memory(options.memory.save_file, *experiment.scenario);
    if (save_problem.empty()) {
      std::printf("leash_sil: memory saved to %s\n", options.memory.save_file.c_str());
    } else {
      std::fprintf(stderr, "leash_sil: memory: %s\n", save_problem.c_str());
    }
  }
  const Probes probes = measure(options, experiment);
  const int status = report(options, experiment, summary, probes);
  return save_problem.empty() ? status : kExitMemorySave;
}
