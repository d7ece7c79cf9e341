#pragma once
// The .msg files of host/telemetry/msg/, built into the program: CMake writes ros2msg_definitions.cpp from them
// when it configures (host/tools/telemetry/CMakeLists.txt), and again whenever one changes.

#include <string_view>

namespace leash::telemetry {

/// The text of host/telemetry/msg/<package>/<Name>.msg for `short_name` "package/Name"; empty when there is none.
std::string_view ros2msg_definition(std::string_view short_name);

}  // namespace leash::telemetry
