// leash_sil through the program itself. Its memory files (sim/apps/sil_memory.hpp): a circuit taught by one run and
// saved with --save-memory loads in a second run (--load-memory) that then needs no teaching correction, and a
// memory file that does not load stops the run with exit code 3 and its reason, never a crash. Its sensor and place
// options reach the simulated devices and the controller.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/memory_file/network_file.hpp"
#include "host/memory_file/read_file.hpp"
#include "tests/support/child_process.hpp"
#include "tests/unit/memory/temporary_directory.hpp"

using namespace leash;
using namespace leash::test;

namespace {

struct SilRun {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr
};

/// leash_sil on the circuit of the default world with `arguments`, at most timeout_s.
SilRun run_sil(const std::string& arguments, double timeout_s) {
  ChildProcess child({"/bin/sh", "-c",
                      "exec " + std::string(LEASH_SIL_EXE) + " --scenario circuit --world " + LEASH_WORLDS_DIR +
                          "/fig4.yaml " + arguments + " 2>&1"});
  SilRun run;
  std::string line;
  while (child.read_line(line, timeout_s)) run.output += line + "\n";
  run.exit_code = child.wait(5.0);
  return run;
}

nlohmann::json result_of(const std::filesystem::path& out) {
  std::ifstream in(out / "result.json");
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("A circuit taught and saved by leash_sil loads in the next run, which needs no correction") {
  TemporaryDirectory directory;
  const std::string memory = (directory / "circuit.leash").string();

  const SilRun taught = run_sil("--seed 1 --reproduce 0 --save-memory " + memory + " --out " +
                                    (directory / "taught").string(), 300.0);
  INFO(taught.output);
  REQUIRE(taught.exit_code == 0);
  CHECK(taught.output.find("leash_sil: memory saved to " + memory) != std::string::npos);
  const nlohmann::json first = result_of(directory / "taught");
  const std::size_t place_cells = first["place_cells"].get<std::size_t>();
  CHECK(first["corrections_total"].get<int>() > 0);

  // The file is the runtime's format: it loads with the runtime's own loader, whole.
  auto network = std::make_unique<Network<DefaultCapacity>>();
  REQUIRE(load_network(memory, *network).ok());
  CHECK(network->place_cells.size() == place_cells);
  CHECK(network->contexts.size() == first["contexts"].get<std::size_t>());

  // Another seed (other noise, another teacher's timing), from the saved memory: taught at once, two clean rounds.
  const SilRun resumed = run_sil("--seed 2 --reproduce 0 --load-memory " + memory + " --out " +
                                     (directory / "resumed").string(), 300.0);
  INFO(resumed.output);
  REQUIRE(resumed.exit_code == 0);
  CHECK(resumed.output.find("leash_sil: memory loaded from " + memory + ": " + std::to_string(place_cells) +
                            " place cells") != std::string::npos);
  const nlohmann::json second = result_of(directory / "resumed");
  CHECK(second["corrections_total"].get<int>() == 0);
  CHECK(second["learning_rounds"].get<int>() == 2);
  CHECK(second["place_cells"].get<std::size_t>() == place_cells);
}

TEST_CASE("A truncated or missing memory file stops leash_sil with exit code 3, naming the file and why") {
  TemporaryDirectory directory;
  const std::string memory = (directory / "memory.leash").string();
  const SilRun saved = run_sil("--seed 1 --max-rounds 1 --reproduce 0 --save-memory " + memory + " --out " +
                                   (directory / "one-round").string(), 120.0);
  INFO(saved.output);
  REQUIRE(std::filesystem::exists(memory));
  FileBytes whole = read_file(memory, 1U << 26U);
  REQUIRE(whole.status.ok());
  const std::string truncated = (directory / "truncated.leash").string();
  {
    std::ofstream out(truncated, std::ios::binary);
    out.write(reinterpret_cast<const char*>(whole.bytes.data()), static_cast<std::streamsize>(whole.bytes.size() / 2));
  }
  const SilRun from_truncated = run_sil("--load-memory " + truncated + " --out " + (directory / "t").string(), 30.0);
  INFO(from_truncated.output);
  CHECK(from_truncated.exit_code == 3);
  CHECK(from_truncated.output.find("leash_sil: load network from " + truncated + ": ") != std::string::npos);
  CHECK(from_truncated.output.find("teaching") == std::string::npos);

  const SilRun from_missing =
      run_sil("--load-memory " + (directory / "absent.leash").string() + " --out " + (directory / "m").string(), 30.0);
  INFO(from_missing.output);
  CHECK(from_missing.exit_code == 3);
  CHECK(from_missing.output.find((directory / "absent.leash").string()) != std::string::npos);
}

TEST_CASE("A memory that cannot be saved is named, the results are still written, and the exit code is 4") {
  TemporaryDirectory directory;
  const std::string unwritable = (directory / "no-such-folder" / "memory.leash").string();
  const SilRun run = run_sil("--seed 1 --max-rounds 1 --reproduce 0 --save-memory " + unwritable + " --out " +
                                 (directory / "out").string(), 120.0);
  INFO(run.output);
  CHECK(run.exit_code == 4);
  CHECK(run.output.find("leash_sil: memory: ") != std::string::npos);
  CHECK(run.output.find(unwritable) != std::string::npos);
  CHECK(std::filesystem::exists(directory / "out" / "result.json"));
}

TEST_CASE("The sensor and place options reach the devices and the controller") {
  TemporaryDirectory directory;
  auto result_with = [&](const std::string& option, const std::string& name) {
    const SilRun run = run_sil("--seed 1 --max-rounds 1 --reproduce 0 " + option + " --out " +
                                   (directory / name).string(), 120.0);
    INFO(run.output);
    REQUIRE((run.exit_code == 0 || run.exit_code == 1));  // one lap does not teach the circuit: 1, not learned
    return result_of(directory / name);
  };
  auto hash_with = [&](const std::string& option, const std::string& name) {
    return result_with(option, name)["trajectory_hash"].get<std::string>();
  };
  const nlohmann::json by_default_result = result_with("", "default");
  const std::string by_default = by_default_result["trajectory_hash"].get<std::string>();
  CHECK(hash_with("--compass-noise-rad 0.017453292", "one-degree") == by_default);
  CHECK(hash_with("--compass-noise-rad 0", "noiseless") != by_default);
  CHECK(hash_with("--place-recruitment-floor 0.4", "floor-default") == by_default);
  // A higher floor takes more of the lap's places for unknown ones, and recruits more place cells.
  CHECK(result_with("--place-recruitment-floor 0.9", "floor-high")["place_cells"].get<int>() >
        by_default_result["place_cells"].get<int>());
  // The heading estimate (the default) reads the encoders, whose scales the seed draws...
  CHECK(hash_with("--heading-time-constant-s 1", "fused") == by_default);
  CHECK(hash_with("--odometry-scale-sigma 0", "exact-odometry") != by_default);
  // ...and the compass alone reads none.
  const std::string compass_alone = hash_with("--heading-time-constant-s 0", "compass-alone");
  CHECK(compass_alone != by_default);
  CHECK(hash_with("--heading-time-constant-s 0 --odometry-scale-sigma 0.1", "compass-alone-odometry-off") ==
        compass_alone);
}
