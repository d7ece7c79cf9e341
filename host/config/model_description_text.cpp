#include "host/config/model_description_text.hpp"

namespace leash {

std::optional<std::size_t> model_switch_index(std::string_view name) {
  for (std::size_t i = 0; i < kModelSwitches.size(); ++i) {
    if (name == kModelSwitches[i].name) return i;
  }
  return std::nullopt;
}

std::optional<ModelDescription> parse_model_description(std::string_view text, std::string& error) {
  const std::size_t base_end = text.find_first_of("+-");
  const std::string_view base = text.substr(0, base_end);
  ModelDescription description;
  if (base == "leash") {
    description = ModelDescription::leash();
  } else if (base == "paper") {
    description = ModelDescription::paper();
  } else {
    error = "model '" + std::string(text) + "': the base must be 'leash' or 'paper'";
    return std::nullopt;
  }
  std::size_t at = base_end;
  while (at != std::string_view::npos) {
    const bool on = text[at] == '+';
    const std::size_t next = text.find_first_of("+-", at + 1);
    const std::string_view name = text.substr(at + 1, next == std::string_view::npos ? next : next - at - 1);
    const std::optional<std::size_t> index = model_switch_index(name);
    if (!index) {
      error = "model '" + std::string(text) + "': no switch named '" + std::string(name) + "'";
      return std::nullopt;
    }
    description.ours[*index] = on;
    at = next;
  }
  return description;
}

std::string to_string(const ModelDescription& description) {
  std::size_t on = 0;
  for (bool ours : description.ours) on += ours ? 1U : 0U;
  const bool from_leash = 2 * on >= description.ours.size();
  std::string text = from_leash ? "leash" : "paper";
  for (std::size_t i = 0; i < kModelSwitches.size(); ++i) {
    if (description.ours[i] == from_leash) continue;
    text += description.ours[i] ? '+' : '-';
    text += kModelSwitches[i].name;
  }
  return text;
}

}  // namespace leash
