#pragma once
// The model description (firmware/control/model_description.hpp) as text, for command lines and config files:
// a base, "leash" (every switch on) or "paper" (every switch off), then "+name" turns a switch on and "-name" off,
// left to right. "paper+place_copies" is the paper's model with our copies of known places;
// "leash-gripper_contexts" is ours without the gripper contexts.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "firmware/control/model_description.hpp"

namespace leash {

/// The index of the switch `name` in kModelSwitches, or nullopt.
std::optional<std::size_t> model_switch_index(std::string_view name);

/// Parses a description (header). On failure returns nullopt and says why in `error`, naming the text and the
/// part of it that is wrong.
std::optional<ModelDescription> parse_model_description(std::string_view text, std::string& error);

/// The shortest text that parses back to `description`: the base nearer to it, then the switches that differ.
std::string to_string(const ModelDescription& description);

}  // namespace leash
