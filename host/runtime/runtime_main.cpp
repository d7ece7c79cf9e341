// leash_runtime: the onboard runtime (docs/runtime.md).
//
//   leash_runtime run --config /etc/leash/robot.yaml      run the robot until SIGTERM or SIGINT
//   leash_runtime check --config /etc/leash/robot.yaml    probe every device, print the status table
//
// Exit codes: 0 ok, 1 a device failed, 2 bad arguments or config, 3 the memory file does not load, 4 the memory
// could not be saved at shutdown.

#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "host/runtime/log/logger.hpp"
#include "host/runtime/runtime.hpp"
#include "host/runtime/runtime_config.hpp"

int main(int argc, char** argv) {
  namespace runtime = leash::runtime;
  CLI::App app{"leash's onboard runtime: the controller on the robot's devices"};
  app.require_subcommand(1);
  std::string config_path;
  runtime::RunOptions options;
  CLI::App* run = app.add_subcommand("run", "run the robot until SIGTERM or SIGINT");
  run->add_option("--config", config_path, "the YAML config (docs/runtime.md)")->required();
  run->add_option("--duration-s", options.duration_s, "stop as on SIGTERM after this long; 0: run until a signal")
      ->check(CLI::NonNegativeNumber);
  CLI::App* check = app.add_subcommand("check", "probe every device and print a status table");
  check->add_option("--config", config_path, "the YAML config (docs/runtime.md)")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : runtime::kExitConfig;
  }
  const runtime::ConfigLoad load = runtime::load_config(config_path);
  if (!load.ok()) {
    std::fprintf(stderr, "leash_runtime: %s\n", load.error.c_str());
    return runtime::kExitConfig;
  }
  // The journal under systemd, stderr elsewhere (host/runtime/log/logger.hpp), at the config's log.level.
  const std::unique_ptr<runtime::LogSink> sink = runtime::make_log_sink();
  const runtime::Logger log(load.config.log.level, *sink);
  try {
    if (run->parsed()) return runtime::run_robot(load.config, options, log);
    return runtime::check_robot(load.config, log);
  } catch (const std::exception& error) {
    log.error(error.what());
    return runtime::kExitDevice;
  }
}
