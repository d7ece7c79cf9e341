#pragma once
// The three inhibition models leash_sil can run, by name (docs/model.md):
//   paper           Eq. 9 alone: the specific contexts of the paper.
//   gripper         and the gripper contexts: a couple detected wrong at a gripper width is not followed at that
//                   width anywhere.
//   width-specific  and a new couple starts inhibited at the gripper widths it was not taught at (the default).

#include <array>
#include <optional>
#include <string_view>

#include "firmware/model/inhibition.hpp"

namespace leash::sim {

inline constexpr std::array<std::string_view, 3> kInhibitionModels{"paper", "gripper", "width-specific"};

/// The parameters of the model `name`, or nullopt for a name not in kInhibitionModels.
inline std::optional<InhibitionParameters> inhibition_model(std::string_view name) {
  if (name == "paper") return InhibitionParameters{.gripper_contexts = false, .width_specific_couples = false};
  if (name == "gripper") return InhibitionParameters{.gripper_contexts = true, .width_specific_couples = false};
  if (name == "width-specific") return InhibitionParameters{};  // the controller's defaults
  return std::nullopt;
}

}  // namespace leash::sim
