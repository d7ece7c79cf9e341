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

/// Reads the child's lines until end of file or timeout_s.
inline SubscriberOutput read_subscriber(ChildProcess& child, double timeout_s) {
  SubscriberOutput output;
  std::string line;
  while (child.read_line(line, timeout_s)) {
    const nlohmann::json message = nlohmann::json::parse(line, nullptr, false);
    if (message.is_object() && message.contains("topic")) {
      output.by_topic[message["topic"].get<std::string>()].push_back(message["data"]);
    }
  }
  return output;
}

}  // namespace leash::test
