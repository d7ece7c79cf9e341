#pragma once
// The JSON lines leash_telemetry echo printed, grouped by topic.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/child_process.hpp"

namespace leash::test {

struct SubscriberOutput {
  std::map<std::string, std::vector<nlohmann::json>> by_topic;

  const std::vector<nlohmann::json>& of(const std::string& topic) const {
    static const std::vector<nlohmann::json> none;
    const auto found = by_topic.find(topic);
    return found == by_topic.end() ? none : found->second;
  }
};

/// Files one printed line under its topic; lines that are not samples are skipped.
inline void add_line(SubscriberOutput& output, const std::string& line) {
  const nlohmann::json message = nlohmann::json::parse(line, nullptr, false);
  if (message.is_object() && message.contains("topic")) {
    output.by_topic[message["topic"].get<std::string>()].push_back(message["data"]);
  }
}

/// Reads the child's lines until end of file or timeout_s.
inline void read_subscriber(ChildProcess& child, double timeout_s, SubscriberOutput& output) {
  std::string line;
  while (child.read_line(line, timeout_s)) add_line(output, line);
}

inline SubscriberOutput read_subscriber(ChildProcess& child, double timeout_s) {
  SubscriberOutput output;
  read_subscriber(child, timeout_s, output);
  return output;
}

/// Reads lines until echo's {"ready":true}; false if it does not come within timeout_s. Samples may come first:
/// one writer can match, and its sample arrive, before the last reader has matched. They are kept in output.
inline bool read_until_ready(ChildProcess& child, double timeout_s, SubscriberOutput& output) {
  std::string line;
  while (child.read_line(line, timeout_s)) {
    if (line == "{\"ready\":true}") return true;
    add_line(output, line);
  }
  return false;
}

inline bool read_until_ready(ChildProcess& child, double timeout_s) {
  SubscriberOutput ignored;
  return read_until_ready(child, timeout_s, ignored);
}

}  // namespace leash::test
