#include "host/tools/telemetry/ros2msg_schema.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "host/tools/telemetry/ros2msg_definitions.hpp"

namespace leash::telemetry {

namespace {

/// "pkg/msg/Name" or "pkg/Name" -> "pkg/Name".
std::string short_name(std::string_view type) {
  const std::size_t first = type.find('/');
  const std::size_t last = type.rfind('/');
  if (first == std::string_view::npos) return std::string(type);
  return std::string(type.substr(0, first)) + std::string(type.substr(last));
}

std::string_view definition(const std::string& name) {
  const std::string_view text = ros2msg_definition(name);
  if (text.empty()) throw std::invalid_argument("no .msg file for " + name + " in host/telemetry/msg");
  return text;
}

/// The message types a definition's fields use ("pkg/Name"), in the order of their fields. A field's type is the
/// line's first word, less an array suffix; only message types have a '/' (constants and primitives have none).
std::vector<std::string> used_types(std::string_view text) {
  std::vector<std::string> types;
  std::istringstream lines{std::string(text)};
  std::string line;
  while (std::getline(lines, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string type;
    if (!(words >> type)) continue;
    type = type.substr(0, type.find('['));
    if (type.find('/') != std::string::npos) types.push_back(short_name(type));
  }
  return types;
}

/// Depth first, each type once, `name` itself excluded.
void collect_dependencies(const std::string& name, std::vector<std::string>& found) {
  for (const std::string& used : used_types(definition(name))) {
    if (std::find(found.begin(), found.end(), used) != found.end()) continue;
    found.push_back(used);
    collect_dependencies(used, found);
  }
}

}  // namespace

std::string ros2_type_name(std::string_view dds_type_name) {
  constexpr std::string_view kMiddle = "::msg::dds_::";
  const std::size_t middle = dds_type_name.find(kMiddle);
  const std::string_view name =
      middle == std::string_view::npos ? std::string_view{} : dds_type_name.substr(middle + kMiddle.size());
  if (middle == 0 || middle == std::string_view::npos || name.size() < 2 || name.back() != '_') {
    throw std::invalid_argument("not a ROS 2 DDS type name: " + std::string(dds_type_name));
  }
  return std::string(dds_type_name.substr(0, middle)) + "/msg/" + std::string(name.substr(0, name.size() - 1));
}

std::string ros2msg_schema(std::string_view ros2_type) {
  const std::string name = short_name(ros2_type);
  std::string schema(definition(name));
  std::vector<std::string> dependencies;
  collect_dependencies(name, dependencies);
  for (const std::string& dependency : dependencies) {
    if (!schema.empty() && schema.back() != '\n') schema += '\n';
    schema += std::string(80, '=') + "\nMSG: " + dependency + "\n" + std::string(definition(dependency));
  }
  return schema;
}

}  // namespace leash::telemetry
