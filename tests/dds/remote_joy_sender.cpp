// A test's remote-teaching sender (tests/dds/test_remote_teaching.cpp): writes scripted Joy commands on
// rt/leash/remote_joy, with or without credentials, with any axes (out of range, NaN) and any stamp age, which a
// gamepad through leash_telemetry teach cannot produce.
//
//   remote_joy_sender --domain-id N --dds-config FILE [--credentials DIR [--identity teacher]]
//                     [--wait-match S] --send AXES@AGE_S*COUNT [--send ...] [--period S]
//
// AXES is four comma-separated floats ("nan" allowed); each command is stamped AGE_S before the wall clock at
// sending. It first waits up to --wait-match for a matched reader (a sender the robot does not accept never
// gets one: it waits the whole time, then sends anyway), prints {"matched":true|false}, then sends.

#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "hal/linux/realtime_clock.hpp"
#include "host/telemetry/remote_joy_writer.hpp"

namespace {

struct Phase {
  leash::JoystickState state;
  double age_s = 0.0;
  int count = 0;
};

Phase parse_phase(const std::string& text) {
  const std::size_t at = text.find('@');
  const std::size_t times = text.find('*');
  if (at == std::string::npos || times == std::string::npos || times < at) {
    throw std::runtime_error("--send wants AXES@AGE_S*COUNT, not " + text);
  }
  Phase phase;
  std::stringstream axes(text.substr(0, at));
  std::string axis;
  for (std::size_t i = 0; i < phase.state.axes.size() && std::getline(axes, axis, ','); ++i) {
    phase.state.axes[i] = std::stof(axis);
  }
  phase.age_s = std::stod(text.substr(at + 1, times - at - 1));
  phase.count = std::stoi(text.substr(times + 1));
  return phase;
}

}  // namespace

int main(int argc, char** argv) {
  leash::telemetry::ParticipantParameters participant;
  std::string credentials;
  std::string identity = "teacher";
  double wait_match_s = 0.0;
  double period_s = 0.05;
  std::vector<std::string> sends;
  CLI::App app{"a test's remote-teaching sender: scripted Joy commands on rt/leash/remote_joy"};
  app.add_option("--domain-id", participant.domain_id, "DDS domain id")->check(CLI::Range(0, 230));
  app.add_option("--dds-config", participant.config_file, "Cyclone DDS config file");
  app.add_option("--credentials", credentials, "DDS Security credentials folder (none: plain DDS)");
  app.add_option("--identity", identity, "the identity in the credentials folder");
  app.add_option("--wait-match", wait_match_s, "wait this long for a matched reader, s");
  app.add_option("--period", period_s, "between commands, s");
  app.add_option("--send", sends, "AXES@AGE_S*COUNT, in order")->type_name("PHASE");
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<Phase> phases;
    for (const std::string& send : sends) phases.push_back(parse_phase(send));
    if (!credentials.empty()) participant.security = leash::telemetry::credentials_in(credentials, identity);
    leash::telemetry::RemoteJoyWriter writer(participant, "leash_test_sender");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_match_s);
    while (writer.matched_readers() == 0 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    std::cout << "{\"matched\":" << (writer.matched_readers() > 0 ? "true" : "false") << "}" << std::endl;
    for (const Phase& phase : phases) {
      for (int k = 0; k < phase.count; ++k) {
        writer.write(phase.state, leash::hal::realtime_now_s() - phase.age_s);
        std::this_thread::sleep_for(std::chrono::duration<double>(period_s));
      }
    }
  } catch (const std::exception& failure) {
    std::fprintf(stderr, "remote_joy_sender: %s\n", failure.what());
    return 2;
  }
  return 0;
}
