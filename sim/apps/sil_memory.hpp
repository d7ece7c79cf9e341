#pragma once
// leash_sil's memory files, --load-memory FILE and --save-memory FILE: the runtime's own format and code
// (docs/memory-format.md, host/memory_file/network_file.hpp), so a memory taught in the simulator is deployed to the
// robot as it is, and one saved by an earlier run, or by the robot, is taught on from here (docs/deploy.md).
//
// The file holds what was learned, not the parameters: load it with the options it was taught with (--model
// above all). A file that does not load (missing, truncated, corrupt, another build's capacities) is an error
// naming the file and the reason, and the run does not start.

#include <CLI/CLI.hpp>

#include <string>

#include "firmware/model/network.hpp"
#include "sim/runner/sil_scenario.hpp"

namespace leash::sim {

struct SilMemoryOptions {
  std::string load_file;  ///< empty: start with an empty memory
  std::string save_file;  ///< empty: do not save
};

/// The exit codes of a memory file that does not load or cannot be saved, as leash_runtime's (host/runtime/runtime.hpp).
inline constexpr int kExitMemoryLoad = 3;
inline constexpr int kExitMemorySave = 4;

void add_memory_options(CLI::App& app, SilMemoryOptions& options);

/// Loads `file` into the scenario (SilScenario::load_memory), with `parameters` (the run's); empty on success, else
/// the reason, naming the file.
std::string load_sil_memory(const std::string& file, const NetworkParameters& parameters, SilScenario& scenario);

/// Saves the scenario's network to `file`, atomically; empty on success, else "cannot save FILE: reason".
std::string save_sil_memory(const std::string& file, const SilScenario& scenario);

}  // namespace leash::sim
