#include <catch2/catch.hpp>

#include <array>

#include "firmware/vision/local_view.hpp"

namespace leash {
namespace {

LocalView filled_view(float value) {
  LocalView view;
  view.values.fill(value);
  return view;
}

TEST_CASE("local_view_similarity is 1 for identical views") {
  LocalView view;
  for (std::size_t i = 0; i < view.values.size(); ++i) view.values[i] = static_cast<float>(i % 7) / 6.0F;
  CHECK(local_view_similarity(view, view) == 1.0F);
}

TEST_CASE("local_view_similarity is 1 - mean |x - w| on hand-computed cases") {
  CHECK(local_view_similarity(filled_view(0.0F), filled_view(1.0F)) == Approx(0.0F).margin(1e-6));
  CHECK(local_view_similarity(filled_view(0.25F), filled_view(0.75F)) == Approx(0.5F));

  // One value of 256 differs by 1: 1 - 1/256.
  LocalView one_off = filled_view(0.0F);
  one_off.values[17] = 1.0F;
  CHECK(local_view_similarity(one_off, filled_view(0.0F)) == Approx(0.99609375F));

  // Half the values differ by 0.5: 1 - (128 * 0.5) / 256 = 0.75; the measure is symmetric.
  LocalView half = filled_view(0.2F);
  for (std::size_t i = 0; i < half.values.size(); i += 2) half.values[i] = 0.7F;
  CHECK(local_view_similarity(half, filled_view(0.2F)) == Approx(0.75F));
  CHECK(local_view_similarity(filled_view(0.2F), half) == Approx(0.75F));
}

TEST_CASE("normalised_local_view maps the darkest sample to 0 and the brightest to 1") {
  std::array<float, LocalView::kSize> raw{};
  for (std::size_t i = 0; i < raw.size(); ++i) raw[i] = 10.0F + 2.0F * static_cast<float>(i);  // 10 .. 520
  const LocalView view = normalised_local_view(raw);
  CHECK(view.values[0] == 0.0F);
  CHECK(view.values[255] == 1.0F);
  CHECK(view.values[51] == Approx(0.2F));  // (112 - 10) / 510
}

TEST_CASE("normalised_local_view makes a flat patch all 0.5") {
  std::array<float, LocalView::kSize> raw{};
  raw.fill(200.0F);
  const LocalView view = normalised_local_view(raw);
  for (const float value : view.values) CHECK(value == 0.5F);
}

}  // namespace
}  // namespace leash
