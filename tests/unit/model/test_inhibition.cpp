// Eq. 9, and the gripper contexts.
#include <catch2/catch.hpp>

#include <array>

#include "firmware/model/inhibition.hpp"
#include "tests/support/small_capacity.hpp"

using namespace leash;
using leash::test::SmallCapacity;
using Inhibition = InhibitionLayer<SmallCapacity>;

namespace {
Inhibition::Layer wrong_layer(std::initializer_list<std::size_t> cells) {
  Inhibition::Layer w{};
  for (std::size_t i : cells) w[i] = 1.0F;
  return w;
}
constexpr GripperWidthClass kOpen = GripperWidthClass::open;
constexpr GripperWidthClass kSmall = GripperWidthClass::small_object;
constexpr GripperWidthClass kBig = GripperWidthClass::big_object;
/// The paper's Eq. 9 alone.
Inhibition paper_layer() {
  return Inhibition(InhibitionParameters{.gripper_contexts = false, .width_specific_couples = false});
}
}  // namespace

TEST_CASE("Eq. 9: W inhibits directly and is associated with the active context") {
  Inhibition layer = paper_layer();
  const Inhibition::Layer& i = layer.update(wrong_layer({2}), 1, true, kOpen);
  CHECK(i[2] == 1.0F);
  CHECK(i[3] == 0.0F);
  CHECK(layer.weight(2, 1) == 1.0F);
  // Later, without W, the context alone inhibits couple 2, and only in context 1.
  CHECK(layer.update(wrong_layer({}), 1, false, kOpen)[2] == 1.0F);
  CHECK(layer.update(wrong_layer({}), 0, false, kOpen)[2] == 0.0F);
  CHECK(layer.update(wrong_layer({}), kNone, false, kOpen)[2] == 0.0F);
}

TEST_CASE("Eq. 9: NC resets the active context's inhibitions before learning the new ones") {
  Inhibition layer = paper_layer();
  layer.update(wrong_layer({2}), 1, true, kOpen);
  layer.update(wrong_layer({5}), 1, true, kOpen);
  CHECK(layer.weight(2, 1) == 0.0F);
  CHECK(layer.weight(5, 1) == 1.0F);
  // A couple wrong again at the start of a new phase stays inhibited (not flipped back to 0).
  layer.update(wrong_layer({5}), 1, true, kOpen);
  CHECK(layer.weight(5, 1) == 1.0F);
}

TEST_CASE("Eq. 9: learning in one context leaves the other contexts' inhibitions alone") {
  Inhibition layer = paper_layer();
  layer.update(wrong_layer({2}), 0, true, kOpen);
  layer.update(wrong_layer({2}), 3, true, kOpen);
  CHECK(layer.weight(2, 0) == 1.0F);
  CHECK(layer.weight(2, 3) == 1.0F);
  layer.update(wrong_layer({}), 3, true, kOpen);  // NC in context 3 with nothing wrong yet: context 3 unlearns
  CHECK(layer.weight(2, 3) == 0.0F);
  CHECK(layer.weight(2, 0) == 1.0F);
  CHECK(layer.inhibited_count(0) == 1);
}

TEST_CASE("a gripper context inhibits a couple wrong with its gripper width everywhere, with no reset") {
  Inhibition layer;
  layer.update(wrong_layer({2}), 1, true, kSmall);
  CHECK(layer.gripper_weight(2, 1) == 1.0F);
  CHECK(layer.gripper_inhibited_count(kSmall) == 1);
  // With a small object, couple 2 is inhibited with no context active and in a context that never saw it...
  CHECK(layer.update(wrong_layer({}), kNone, false, kSmall)[2] == 1.0F);
  CHECK(layer.update(wrong_layer({}), 4, false, kSmall)[2] == 1.0F);
  // ...even after that context's NC reset, which empties only what the context itself learned...
  layer.update(wrong_layer({}), 1, true, kSmall);
  CHECK(layer.weight(2, 1) == 0.0F);
  CHECK(layer.update(wrong_layer({}), 1, false, kSmall)[2] == 1.0F);
  // ...but not with the gripper open or holding a big object, and no other couple.
  CHECK(layer.update(wrong_layer({}), kNone, false, kOpen)[2] == 0.0F);
  CHECK(layer.update(wrong_layer({}), 1, false, kBig)[2] == 0.0F);
  CHECK(layer.update(wrong_layer({}), kNone, false, kSmall)[3] == 0.0F);
  CHECK(layer.gripper_inhibited_count(kOpen) == 0);
  CHECK(layer.gripper_inhibited_count(kBig) == 0);
}

TEST_CASE("a gripper context learns at the rate of W, and clear() forgets it") {
  Inhibition layer;
  Inhibition::Layer half{};
  half[5] = 0.5F;
  layer.update(half, kNone, false, kBig);
  CHECK(layer.gripper_weight(5, 2) == Approx(0.5F));
  layer.update(half, kNone, false, kBig);
  CHECK(layer.gripper_weight(5, 2) == Approx(0.75F));
  CHECK(layer.update(wrong_layer({}), kNone, false, kBig)[5] == Approx(0.75F));
  layer.clear();
  CHECK(layer.gripper_weight(5, 2) == 0.0F);
  CHECK(layer.update(wrong_layer({}), kNone, false, kBig)[5] == 0.0F);
}

TEST_CASE("without gripper contexts, nothing is learned beyond Eq. 9") {
  Inhibition layer = paper_layer();
  layer.update(wrong_layer({2}), kNone, true, kSmall);
  CHECK(layer.gripper_weight(2, 1) == 0.0F);
  CHECK(layer.update(wrong_layer({}), kNone, false, kSmall)[2] == 0.0F);
}

TEST_CASE("releasing a place cell from a gripper context leaves the other widths and Eq. 9 alone") {
  Inhibition layer;
  layer.update(wrong_layer({2, 3}), 1, true, kSmall);
  layer.update(wrong_layer({2}), kNone, false, kBig);
  layer.release_gripper(2, kSmall);
  CHECK(layer.gripper_weight(2, 1) == 0.0F);
  CHECK(layer.gripper_weight(3, 1) == 1.0F);
  CHECK(layer.gripper_weight(2, 2) == 1.0F);
  CHECK(layer.weight(2, 1) == 1.0F);  // context 1's own inhibition of couple 2 stays
  CHECK(layer.update(wrong_layer({}), kNone, false, kSmall)[2] == 0.0F);
  CHECK(layer.update(wrong_layer({}), 1, false, kSmall)[2] == 1.0F);
}

TEST_CASE("a new couple starts free at the gripper width it is taught at, inhibited at the others") {
  Inhibition layer;
  layer.update(wrong_layer({4}), kNone, true, kOpen);  // what place cell 4 held before: reset by the recruitment
  layer.recruited(4, kSmall);
  CHECK(layer.gripper_weight(4, 0) == 1.0F);
  CHECK(layer.gripper_weight(4, 1) == 0.0F);
  CHECK(layer.gripper_weight(4, 2) == 1.0F);
  CHECK(layer.update(wrong_layer({}), kNone, false, kSmall)[4] == 0.0F);
  CHECK(layer.update(wrong_layer({}), 3, false, kBig)[4] == 1.0F);
  CHECK(layer.gripper_weight(5, 0) == 0.0F);  // no other couple

  SECTION("without width-specific couples, a new couple is free at every width") {
    Inhibition general(InhibitionParameters{.gripper_contexts = true, .width_specific_couples = false});
    general.update(wrong_layer({4}), kNone, true, kOpen);
    general.recruited(4, kSmall);
    for (std::size_t g = 0; g < Inhibition::kGripperWidths; ++g) CHECK(general.gripper_weight(4, g) == 0.0F);
  }
  SECTION("with Eq. 9 alone, a recruitment leaves the gripper weights at zero") {
    Inhibition paper = paper_layer();
    paper.recruited(4, kSmall);
    CHECK(paper.update(wrong_layer({}), kNone, false, kOpen)[4] == 0.0F);
  }
}

TEST_CASE("Eq. 9 as written (learning not gated by context): a couple wrong here loses its inhibition everywhere") {
  InhibitionParameters parameters{.gripper_contexts = false, .width_specific_couples = false};
  parameters.learning_gated_by_context = false;
  Inhibition literal(parameters);
  literal.update(wrong_layer({2}), 0, true, kOpen);
  CHECK(literal.weight(2, 0) == 1.0F);
  // W_i (C^a_j I_i - w_ij) with C^a_0 = 0: context 0's stored 1 is erased while couple 2 is wrong in context 3...
  literal.update(wrong_layer({2}), 3, true, kOpen);
  CHECK(literal.weight(2, 0) == 0.0F);
  CHECK(literal.weight(2, 3) == 1.0F);
  // ...and with no context active, in every context.
  literal.update(wrong_layer({2}), kNone, false, kOpen);
  CHECK(literal.weight(2, 3) == 0.0F);
}

TEST_CASE("Eq. 9 as written (both terms in one step): a couple wrong again at NC drops to 0, then comes back") {
  InhibitionParameters parameters{.gripper_contexts = false, .width_specific_couples = false};
  parameters.reset_before_learning = false;
  Inhibition literal(parameters);
  literal.update(wrong_layer({5}), 1, true, kOpen);  // from 0: W (I - 0) - 0 = 1
  CHECK(literal.weight(5, 1) == 1.0F);
  CHECK(literal.update(wrong_layer({5}), 1, true, kOpen)[5] == 1.0F);  // I from the stored 1, with W
  CHECK(literal.weight(5, 1) == 0.0F);                                 // 1 + (1 - 1) - 1
  literal.update(wrong_layer({5}), 1, false, kOpen);
  CHECK(literal.weight(5, 1) == 1.0F);
}

TEST_CASE("Eq. 9's V^PC term: a recruitment in a context resets its inhibitions only when reset_on_recruitment") {
  InhibitionParameters parameters{.gripper_contexts = false, .width_specific_couples = false};
  Inhibition ours(parameters);
  ours.update(wrong_layer({2}), 1, true, kOpen);
  ours.recruited_in_context(1);
  CHECK(ours.weight(2, 1) == 1.0F);
  parameters.reset_on_recruitment = true;
  Inhibition paper(parameters);
  paper.update(wrong_layer({2}), 1, true, kOpen);
  paper.update(wrong_layer({3}), 0, true, kOpen);
  paper.recruited_in_context(1);
  CHECK(paper.weight(2, 1) == 0.0F);
  CHECK(paper.weight(3, 0) == 1.0F);
}

TEST_CASE("a couple wrong with an obstacle ahead is left to the specific context, not kept by the gripper context") {
  Inhibition layer;
  const Inhibition::Layer& during = layer.update(wrong_layer({2}), 1, true, kBig, true);
  CHECK(during[2] == 1.0F);              // W inhibits it now...
  CHECK(layer.weight(2, 1) == 1.0F);     // ...and the active context learns it...
  CHECK(layer.gripper_weight(2, 2) == 0.0F);  // ...but the big object's gripper context does not
  CHECK(layer.update(wrong_layer({}), kNone, false, kBig)[2] == 0.0F);
  CHECK(layer.update(wrong_layer({}), 1, false, kBig)[2] == 1.0F);

  Inhibition keeps_all(InhibitionParameters{.gripper_contexts_ignore_obstacles = false});
  keeps_all.update(wrong_layer({2}), 1, true, kBig, true);
  CHECK(keeps_all.gripper_weight(2, 2) == 1.0F);
}

TEST_CASE("the general inhibition is I without the active context's w^I") {
  Inhibition layer;
  layer.update(wrong_layer({2}), 1, true, kOpen, true);  // context 1 learns couple 2, the gripper context does not
  layer.update(wrong_layer({3}), kNone, true, kOpen);   // the open gripper context keeps couple 3
  const Inhibition::Layer& in_context = layer.update(wrong_layer({}), 1, false, kOpen);
  CHECK(in_context[2] == 1.0F);
  CHECK(in_context[3] == 1.0F);
  CHECK(layer.general_inhibition()[2] == 0.0F);
  CHECK(layer.general_inhibition()[3] == 1.0F);
}
