#pragma once
// A received telemetry message as JSON, field names as in the .msg files (host/telemetry/msg/leash_msgs/).

#include <nlohmann/json.hpp>

#include "host/telemetry/dds_topics.hpp"

namespace leash::telemetry {

/// `sample` points to the idlc struct of `topic`'s type.
nlohmann::json message_json(Topic topic, const void* sample);

}  // namespace leash::telemetry
