#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <memory>

#include "firmware/common/angles.hpp"
#include "firmware/vision/azimuth.hpp"
#include "firmware/vision/landmark_extractor.hpp"
#include "tests/support/synthetic_images.hpp"

namespace leash {
namespace {

using Landmarks = BoundedVector<Landmark, kMaxLandmarksPerImage>;

void check_well_formed(const Landmarks& landmarks, const VisionParameters& parameters) {
  for (std::size_t i = 0; i < landmarks.size(); ++i) {
    const Landmark& landmark = landmarks[i];
    REQUIRE(std::isfinite(landmark.saliency));
    CHECK(landmark.saliency >= parameters.saliency_threshold);
    if (i > 0) CHECK(landmark.saliency <= landmarks[i - 1].saliency);  // strongest first
    REQUIRE(std::isfinite(landmark.azimuth_rad));
    CHECK(landmark.azimuth_rad >= 0.0F);
    CHECK(landmark.azimuth_rad < kTwoPi);
    for (const float value : landmark.view.values) {
      REQUIRE(std::isfinite(value));
      REQUIRE(value >= 0.0F);
      REQUIRE(value <= 1.0F);
    }
  }
}

TEST_CASE("all-black and all-white images give no landmark and clear the output") {
  auto extractor = std::make_unique<LandmarkExtractor>();
  Landmarks landmarks;
  landmarks.push_back(Landmark{});
  extractor->extract(*test::uniform_image(0), 0.0F, 0.0F, landmarks);
  CHECK(landmarks.empty());
  landmarks.push_back(Landmark{});
  extractor->extract(*test::uniform_image(255), 1.0F, 2.0F, landmarks);
  CHECK(landmarks.empty());
}

TEST_CASE("a busy image fills max_points_per_image with well-formed landmarks") {
  auto extractor = std::make_unique<LandmarkExtractor>();
  Landmarks landmarks;
  extractor->extract(*test::random_rectangles_image(2024U, 150), 0.3F, -0.2F, landmarks);
  CHECK(landmarks.size() == extractor->parameters().max_points_per_image);
  CHECK(extractor->salient_points().size() == landmarks.size());
  check_well_formed(landmarks, extractor->parameters());
  for (std::size_t i = 0; i < landmarks.size(); ++i) {
    const auto x_px = static_cast<float>(extractor->salient_points()[i].x_px);
    CHECK(landmarks[i].azimuth_rad == pixel_azimuth_rad(x_px, 0.3F, -0.2F));
    CHECK(landmarks[i].saliency == extractor->salient_points()[i].saliency);
  }
}

TEST_CASE("max_points_per_image is clamped to the per-image capacity and smaller limits keep the strongest") {
  auto busy = test::random_rectangles_image(99U, 200);
  Landmarks reference;
  VisionParameters unlimited;
  unlimited.max_points_per_image = 1000;
  auto extractor = std::make_unique<LandmarkExtractor>(unlimited);
  extractor->extract(*busy, 0.0F, 0.0F, reference);
  CHECK(reference.size() == kMaxLandmarksPerImage);
  check_well_formed(reference, unlimited);

  VisionParameters three;
  three.max_points_per_image = 3;
  auto small = std::make_unique<LandmarkExtractor>(three);
  Landmarks strongest;
  small->extract(*busy, 0.0F, 0.0F, strongest);
  REQUIRE(strongest.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(strongest[i].saliency == reference[i].saliency);
    CHECK(strongest[i].azimuth_rad == reference[i].azimuth_rad);
  }

  VisionParameters none;
  none.max_points_per_image = 0;
  auto disabled = std::make_unique<LandmarkExtractor>(none);
  disabled->extract(*busy, 0.0F, 0.0F, strongest);
  CHECK(strongest.empty());
}

TEST_CASE("saturated noise and extreme angles give finite landmarks") {
  auto noise = test::uniform_image(0);
  std::uint32_t state = 1U;
  for (std::uint8_t& pixel : noise->pixels) {
    state = state * 1664525U + 1013904223U;
    pixel = (state >> 31U) != 0U ? 255 : 0;
  }
  auto extractor = std::make_unique<LandmarkExtractor>();
  Landmarks landmarks;
  extractor->extract(*noise, 1000.0F, -1000.0F, landmarks);
  CHECK(!landmarks.empty());
  check_well_formed(landmarks, extractor->parameters());
}

TEST_CASE("the same image at another heading turns every azimuth by the heading change") {
  auto busy = test::random_rectangles_image(5U, 150);
  auto extractor = std::make_unique<LandmarkExtractor>();
  Landmarks north;
  Landmarks turned;
  extractor->extract(*busy, 0.0F, 0.0F, north);
  extractor->extract(*busy, 1.0F, 0.5F, turned);
  REQUIRE(north.size() == turned.size());
  REQUIRE(!north.empty());
  for (std::size_t i = 0; i < north.size(); ++i) {
    CHECK(circular_distance(turned[i].azimuth_rad, north[i].azimuth_rad + 1.5F) < 1e-5F);
    CHECK(local_view_similarity(turned[i].view, north[i].view) == 1.0F);
  }
}

}  // namespace
}  // namespace leash
