#pragma once
// A software-in-the-loop scenario: the Simulation, a task, and the teacher who knows the task and the true pose.
// Rounds are laps for `circuit` (the paper's first experiment) and pick-and-place rounds for `pick-and-place`
// (the second: fetch at P, drop a small object at A and a big one at B, back to P; objects alternate small, big).
// A world's occasional blocks (Block::presence) stand in the room in a round or not, drawn from the run's seed as
// the round starts.
// While it runs it records what the figures need: the trajectory, where each place cell and context was recruited,
// and, in reproduction, how often each context changed the winning place cell.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/geometry/floor_point.hpp"
#include "sim/runner/excursion.hpp"
#include "sim/runner/simulation.hpp"
#include "sim/runner/step_observer.hpp"
#include "sim/runner/step_trace.hpp"
#include "sim/teacher/circuit_task.hpp"
#include "sim/teacher/heading_teacher.hpp"
#include "sim/teacher/standing_still.hpp"
#include "sim/teacher/pick_and_place_task.hpp"
#include "sim/world/splitmix64.hpp"

namespace leash::sim {

enum class ScenarioKind : std::uint8_t { circuit, pick_and_place };

struct SilScenarioParameters {
  ScenarioKind kind = ScenarioKind::pick_and_place;
  HeadingTeacherParameters teacher;
  /// The circuit: a counter-clockwise loop of 1.2 m around the room's centre, clear of the Fig. 4 blocks.
  CircuitTaskParameters circuit{3.0F, 3.0F, 1.2F};
  PickAndPlaceParameters pick_and_place;
  /// Teaching from starts away from the routes (excursion.hpp); none by default.
  ExcursionParameters excursions;
  double max_round_time_s = 300.0;       ///< a round not done by then is reported as not completed
  double trajectory_sample_period_s = 0.25;
};

struct RoundReport {
  int round = 0;
  std::string object = "none";  ///< "none" (circuit), "small", "big"
  std::uint32_t corrections = 0;
  std::uint32_t collisions = 0;  ///< times the robot met a wall or a block in the round
  bool completed = false;
  std::size_t place_cells = 0;
  std::size_t contexts = 0;
  double sim_time_s = 0.0;      ///< at the end of the round
  std::uint32_t occasional_blocks_present = 0;  ///< the world's occasional blocks standing in this round
};

struct PlaceCellRecord {
  Pose2D recruited_at;  ///< ground truth where (and heading when) the cell was recruited
  bool loaded = false;  ///< from a loaded memory (load_memory): recruited by an earlier run, where is not known
  int copy_of = kNone;  ///< the place cell it copies (a couple on a known place); kNone: a new place cell
  GripperWidthClass gripper = GripperWidthClass::open;  ///< GS when its couple was taught
};

/// One teacher correction, as it started: where, in which part of the task, and what the controller saw.
struct CorrectionRecord {
  int round = 0;
  Pose2D pose;                   ///< ground truth when the joystick was first deflected
  std::string object = "none";   ///< "none" (circuit), "small", "big"
  std::string phase = "lap";     ///< "lap" (circuit), "to_pick", "to_drop", "to_return"
  int raw_winner = kNone;        ///< argmax PC^R
  int winner = kNone;            ///< i_M, the couple the controller followed
  int active_context = kNone;    ///< C^a
};

struct ContextRecord {
  FloorPoint recruited_at;
  int place_cell = kNone;                  ///< the raw winner it encodes
  /// Reproduction steps where its inhibitions or home-context ties made a couple of another direction win than
  /// would have won without it (NavigatorState::context_free_winner).
  std::uint64_t changed_winner_steps = 0;
  bool loaded = false;                     ///< from a loaded memory (load_memory): where is not known
};

class SilScenario {
 public:
  SilScenario(const WorldDescription& world, const SimulationParameters& simulation,
              const SilScenarioParameters& parameters);

  /// Starts from `network` (a memory an earlier run or the robot saved) instead of an empty one, before the first
  /// round. Its place cells and contexts are recorded as loaded: the file does not say where they were recruited.
  void load_memory(const Network<DefaultCapacity>& network);
  /// Runs one round (for pick-and-place the first call also drives the approach to P).
  RoundReport run_round();
  /// The excursions of the parameters, open, small and big in turn, from starts drawn from the run's seed; what they
  /// teach joins the robot's network (as a loaded memory: its short-term state starts afresh) and the records.
  std::vector<ExcursionReport> run_excursions();
  /// From now on, the trajectory goes to the reproduction record and winner changes are counted.
  void start_reproduction() { reproducing_ = true; }
  /// From now on, every control step is written to `trace` (nullptr: stop tracing). The trace must outlive its use.
  void set_trace(StepTrace* trace) { trace_ = trace; }
  /// From now on, `observer` sees every control step (nullptr: stop). It must outlive its use.
  void set_step_observer(StepObserver* observer) { observer_ = observer; }

  const Simulation& simulation() const { return simulation_; }
  const HeadingTeacher& teacher() const { return teacher_; }
  const std::vector<FloorPoint>& learning_trajectory() const { return learning_trajectory_; }
  const std::vector<FloorPoint>& reproduction_trajectory() const { return reproduction_trajectory_; }
  const std::vector<PlaceCellRecord>& place_cells() const { return place_cells_; }
  const std::vector<ContextRecord>& contexts() const { return contexts_; }
  const std::vector<CorrectionRecord>& corrections() const { return corrections_; }
  /// FNV-1a over every control step's true pose: equal for equal runs, bit for bit.
  std::uint64_t trajectory_hash() const { return trajectory_hash_; }

 private:
  Guidance guide();
  /// Draws, for each occasional block of the world, whether it stands in the room this round; returns how many do.
  std::uint32_t place_occasional_blocks();
  void step();
  void record();
  void record_correction();

  SilScenarioParameters parameters_;
  Simulation simulation_;
  HeadingTeacher teacher_;
  StandingStill standing_still_;
  CircuitTask circuit_;
  PickAndPlaceTask pick_and_place_;
  SplitMix64 presence_draws_;  ///< the occasional blocks' rounds, from the run's seed
  int rounds_ = 0;
  bool reproducing_ = false;
  bool round_completed_ = false;
  double next_sample_s_ = 0.0;
  std::vector<FloorPoint> learning_trajectory_;
  std::vector<FloorPoint> reproduction_trajectory_;
  std::vector<PlaceCellRecord> place_cells_;
  std::vector<ContextRecord> contexts_;
  std::vector<CorrectionRecord> corrections_;
  std::uint64_t trajectory_hash_ = 14695981039346656037ULL;
  StepTrace* trace_ = nullptr;
  StepObserver* observer_ = nullptr;
};

const char* to_string(ScenarioKind kind);

}  // namespace leash::sim
