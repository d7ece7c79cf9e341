#pragma once
// What the remote-teaching tests share (test_remote_teaching, test_runtime_remote_teaching): fresh credentials
// and remote_joy_sender's command line, with their time bounds. The including target defines LEASH_TEST_OUT,
// LEASH_MAKE_CREDENTIALS, LEASH_REMOTE_JOY_SENDER and LEASH_DDS_LOOPBACK_CONFIG.

#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/child_process.hpp"

namespace leash::test {

/// The DDS Security handshake on a loaded machine, and any helper process, are waited for this long at most.
constexpr double kHandshakeTimeout_s = 20.0;
constexpr double kProcessTimeout_s = 30.0;

/// Fresh credentials (a new CA) in the build folder.
inline std::string make_credentials(const std::string& name) {
  const std::string dir = std::string(LEASH_TEST_OUT) + "/" + name;
  std::filesystem::remove_all(dir);
  ChildProcess script({"/bin/bash", LEASH_MAKE_CREDENTIALS, dir});
  REQUIRE(script.wait(kProcessTimeout_s) == 0);
  return dir;
}

/// remote_joy_sender's command line; credentials empty: a plain participant.
inline std::vector<std::string> sender(std::uint32_t domain_id, const std::string& credentials, double wait_match_s,
                                       const std::vector<std::string>& sends) {
  std::vector<std::string> command{LEASH_REMOTE_JOY_SENDER, "--domain-id", std::to_string(domain_id), "--dds-config",
                                   LEASH_DDS_LOOPBACK_CONFIG, "--wait-match", std::to_string(wait_match_s)};
  if (!credentials.empty()) {
    command.push_back("--credentials");
    command.push_back(credentials);
  }
  for (const std::string& send : sends) {
    command.push_back("--send");
    command.push_back(send);
  }
  return command;
}

}  // namespace leash::test
