#include "sim/apps/sil_memory.hpp"

#include <memory>

#include "host/memory_file/network_file.hpp"

namespace leash::sim {

void add_memory_options(CLI::App& app, SilMemoryOptions& options) {
  app.add_option("--load-memory", options.load_file,
                 "start from this memory file (leash_runtime's format, docs/memory-format.md) instead of an empty "
                 "memory: teach on from an earlier run or from the robot");
  app.add_option("--save-memory", options.save_file,
                 "when the run ends, save the memory to this file (atomically), to deploy it to the robot or teach on "
                 "from it (docs/deploy.md); it may be the --load-memory file");
}

std::string load_sil_memory(const std::string& file, const NetworkParameters& parameters, SilScenario& scenario) {
  // On the heap: a network is megabytes.
  auto network = std::make_unique<Network<DefaultCapacity>>(parameters);
  const FileStatus loaded = load_network(file, *network);
  if (!loaded.ok()) return loaded.message;
  scenario.load_memory(*network);
  return {};
}

std::string save_sil_memory(const std::string& file, const SilScenario& scenario) {
  const FileStatus saved = save_network(file, scenario.simulation().controller().navigator().network());
  return saved.ok() ? std::string() : "cannot save " + file + ": " + saved.message;
}

}  // namespace leash::sim
