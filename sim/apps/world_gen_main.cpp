// leash_world_gen: writes pick-and-place worlds drawn from seeds (sim/world/world_generator.hpp), as world files
// (docs/world-format.md) for leash_sil --world.
//
//   leash_world_gen --seed 7 --out /tmp/world-7.yaml        one world
//   leash_world_gen --seeds 1-100 --out-dir out/worlds      out/worlds/world-1.yaml ... world-100.yaml
//
// The same seed writes the same bytes on every platform. --out-dir is created when missing; --out's folder must
// exist. Exit code: 0 every world written, 1 a seed drew no world (the others are still written), 2 bad arguments
// or a file that cannot be written, with a one-line reason on stderr.

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include "sim/world/world_generator.hpp"
#include "sim/world/world_writer.hpp"

namespace {

using namespace leash::sim;

constexpr int kBadArguments = 2;
constexpr const char* kSeedRange = "0..18446744073709551615";

/// A seed written as decimal digits only: from_chars refuses a sign, so "-1" does not wrap around to 2^64 - 1.
std::optional<std::uint64_t> parse_seed(std::string_view text) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

struct SeedRange {
  std::uint64_t first = 0;
  std::uint64_t last = 0;
};

/// "FIRST-LAST", both included; the reason in `problem` when the text is not one.
std::optional<SeedRange> parse_seed_range(const std::string& text, std::string& problem) {
  const std::size_t dash = text.find('-');
  const std::optional<std::uint64_t> first =
      dash == std::string::npos ? std::nullopt : parse_seed(std::string_view(text).substr(0, dash));
  const std::optional<std::uint64_t> last =
      dash == std::string::npos ? std::nullopt : parse_seed(std::string_view(text).substr(dash + 1));
  if (!first || !last) {
    problem = "--seeds: expected FIRST-LAST with seeds in " + std::string(kSeedRange) + ", e.g. 1-100, found '" +
              text + "'";
    return std::nullopt;
  }
  if (*first > *last) {
    problem = "--seeds " + text + ": the range is reversed (FIRST " + std::to_string(*first) + " > LAST " +
              std::to_string(*last) + ")";
    return std::nullopt;
  }
  return SeedRange{*first, *last};
}

int fail(const std::string& message) {
  std::fprintf(stderr, "leash_world_gen: %s\n", message.c_str());
  return kBadArguments;
}

enum class Outcome { written, no_world, unwritable };

/// Draws the world of `seed` and writes it to `path`; says on stdout what was written, on stderr why not.
Outcome write_world(std::uint64_t seed, const std::string& path) {
  const WorldGeneration generation = generate_world(seed);
  if (!generation.ok()) {
    std::fprintf(stderr, "leash_world_gen: %s\n", generation.error().c_str());
    return Outcome::no_world;
  }
  const WorldDescription& world = generation.world();
  if (const std::error_code error = write_world_file(path, world, generated_world_comment(seed))) {
    fail("cannot write " + path + ": " + error.message());
    return Outcome::unwritable;
  }
  std::printf("%s: seed %llu, %.3f m x %.3f m, %zu pictures\n", path.c_str(), static_cast<unsigned long long>(seed),
              static_cast<double>(world.room_width_m), static_cast<double>(world.room_depth_m), world.pictures.size());
  return Outcome::written;
}

}  // namespace

int main(int argc, char** argv) {
  std::string seed_text;
  std::string out;
  std::string seeds_text;
  std::string out_dir;
  CLI::App app{"leash world generator: pick-and-place world files drawn from seeds (docs/world-format.md)"};
  CLI::Option* seed =
      app.add_option("--seed", seed_text, std::string("the world's seed, ") + kSeedRange)->type_name("N");
  CLI::Option* file = app.add_option("--out", out, "with --seed: the world file to write")->type_name("FILE");
  CLI::Option* seeds =
      app.add_option("--seeds", seeds_text, "a range of seeds, both included")->type_name("FIRST-LAST");
  CLI::Option* folder =
      app.add_option("--out-dir", out_dir, "with --seeds: the folder for world-N.yaml (made if missing)")
          ->type_name("DIR");
  seed->needs(file)->excludes(seeds)->excludes(folder);
  file->needs(seed);
  seeds->needs(folder);
  folder->needs(seeds);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::ParseError& error) {
    return fail(std::string(error.what()) + " (--help for usage)");
  }

  if (seed->count() > 0) {
    const std::optional<std::uint64_t> value = parse_seed(seed_text);
    if (!value) return fail("--seed: expected a seed in " + std::string(kSeedRange) + ", found '" + seed_text + "'");
    const Outcome outcome = write_world(*value, out);
    return outcome == Outcome::written ? 0 : outcome == Outcome::no_world ? 1 : kBadArguments;
  }
  if (seeds->count() == 0) return fail("give --seed N --out FILE, or --seeds FIRST-LAST --out-dir DIR");

  std::string problem;
  const std::optional<SeedRange> range = parse_seed_range(seeds_text, problem);
  if (!range) return fail(problem);
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error || !std::filesystem::is_directory(out_dir, error)) {
    return fail("cannot create the folder " + out_dir + ": " +
                (error ? error.message() : std::string("a file of that name is in the way")));
  }
  bool every_world = true;
  for (std::uint64_t value = range->first;; ++value) {
    const std::string path = (std::filesystem::path(out_dir) / ("world-" + std::to_string(value) + ".yaml")).string();
    const Outcome outcome = write_world(value, path);
    if (outcome == Outcome::unwritable) return kBadArguments;
    every_world = every_world && outcome == Outcome::written;
    if (value == range->last) break;  // not value <= last: LAST may be the largest seed
  }
  return every_world ? 0 : 1;
}
