#include <catch2/catch.hpp>

#include <memory>

#include "firmware/vision/gradient.hpp"
#include "tests/support/synthetic_images.hpp"

namespace leash {
namespace {

TEST_CASE("gradient_magnitude of a vertical step is c/2 on the two pixels beside it") {
  auto image = test::uniform_image(0);
  test::fill_rectangle(*image, 80, 0, GrayImage::kWidth_px, GrayImage::kHeight_px, 200);
  auto magnitude = std::make_unique<FloatImage>();
  gradient_magnitude(*image, *magnitude);
  const float half_contrast = 0.5F * 200.0F / 255.0F;
  for (const int y : {0, 60, GrayImage::kHeight_px - 1}) {  // the top and bottom rows too: no frame edge
    CHECK(magnitude->at(79, y) == Approx(half_contrast));
    CHECK(magnitude->at(80, y) == Approx(half_contrast));
    CHECK(magnitude->at(78, y) == 0.0F);
    CHECK(magnitude->at(81, y) == 0.0F);
    CHECK(magnitude->at(0, y) == 0.0F);
    CHECK(magnitude->at(GrayImage::kWidth_px - 1, y) == 0.0F);
  }
}

TEST_CASE("gradient_magnitude of a flat image is zero everywhere including the borders") {
  auto image = test::uniform_image(137);
  auto magnitude = std::make_unique<FloatImage>();
  magnitude->values.fill(-1.0F);
  gradient_magnitude(*image, *magnitude);
  for (const float value : magnitude->values) REQUIRE(value == 0.0F);
}

}  // namespace
}  // namespace leash
