#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>

#include "firmware/common/angles.hpp"
#include "firmware/vision/landmark_extractor.hpp"
#include "firmware/vision/log_polar.hpp"
#include "tests/support/synthetic_images.hpp"

namespace leash {
namespace {

float value_at(const LocalView& view, int ring, int sector) {
  return view.values[static_cast<std::size_t>(ring * LocalView::kSectors + sector)];
}

float ring_radius_px(int ring) { return 5.0F * std::pow(21.0F / 5.0F, static_cast<float>(ring) / 15.0F); }

TEST_CASE("log-polar rings run from 5 to 21 px with sector 0 along +x and sector 4 along +y") {
  const VisionParameters parameters;
  // Gray level = column: around x = 80 the samples span 80 - 21 .. 80 + 21, normalised over 42 levels.
  auto ramp_x = std::make_unique<GrayImage>();
  for (int y = 0; y < GrayImage::kHeight_px; ++y) {
    for (int x = 0; x < GrayImage::kWidth_px; ++x) ramp_x->at(x, y) = static_cast<std::uint8_t>(x);
  }
  const LocalView view = sample_log_polar_view(*ramp_x, 80.0F, 60.0F, parameters);
  CHECK(value_at(view, 15, 0) == Approx(1.0F));
  CHECK(value_at(view, 15, 8) == Approx(0.0F).margin(1e-5));
  CHECK(value_at(view, 0, 0) == Approx(26.0F / 42.0F));  // x = 85
  CHECK(value_at(view, 0, 8) == Approx(16.0F / 42.0F));  // x = 75
  CHECK(value_at(view, 8, 0) == Approx((21.0F + ring_radius_px(8)) / 42.0F));  // r = 10.75 px
  CHECK(value_at(view, 8, 2) == Approx((21.0F + ring_radius_px(8) * std::cos(kPi / 4.0F)) / 42.0F));
  for (int ring = 0; ring < LocalView::kRings; ++ring) {
    CHECK(value_at(view, ring, 4) == Approx(0.5F));   // straight down: same column
    CHECK(value_at(view, ring, 12) == Approx(0.5F));  // straight up
  }

  // Gray level = 2 * row: sector 4 (+y, down the image) is the brightest.
  auto ramp_y = std::make_unique<GrayImage>();
  for (int y = 0; y < GrayImage::kHeight_px; ++y) {
    for (int x = 0; x < GrayImage::kWidth_px; ++x) ramp_y->at(x, y) = static_cast<std::uint8_t>(2 * y);
  }
  const LocalView view_y = sample_log_polar_view(*ramp_y, 80.0F, 60.0F, parameters);
  CHECK(value_at(view_y, 15, 4) == Approx(1.0F));
  CHECK(value_at(view_y, 15, 12) == Approx(0.0F).margin(1e-5));
  CHECK(value_at(view_y, 15, 0) == Approx(0.5F));
}

// A textured blob: a few Gaussian spots of different sizes around its centre, asymmetric so it has a pattern.
constexpr std::array<test::GaussianSpot, 4> kBlob{{
    {0.0F, 0.0F, 3.0F, 140.0F}, {5.0F, -3.0F, 1.8F, 90.0F}, {-4.0F, 5.0F, 2.2F, 70.0F}, {-5.0F, -4.0F, 1.5F, -20.0F}}};
constexpr float kBlobX_px = 60.0F;
constexpr float kBlobY_px = 60.0F;

/// The blob, shifted by (dx, dy), next to a bright rectangle whose top-left corner is a different structure.
std::unique_ptr<GrayImage> blob_scene(float dx_px, float dy_px) {
  auto image = test::uniform_image(30);
  test::fill_rectangle(*image, 100, 90, GrayImage::kWidth_px, GrayImage::kHeight_px, 200);
  test::add_gaussian_spots(*image, kBlob, kBlobX_px + dx_px, kBlobY_px + dy_px);
  return image;
}

/// The landmark whose salient point is nearest (x_px, y_px).
const Landmark& landmark_near(const LandmarkExtractor& extractor,
                              const BoundedVector<Landmark, kMaxLandmarksPerImage>& landmarks, float x_px, float y_px) {
  std::size_t best = 0;
  float best_distance_px = 1e9F;
  for (std::size_t i = 0; i < landmarks.size(); ++i) {
    const SalientPoint& point = extractor.salient_points()[i];
    const float distance_px =
        std::hypot(static_cast<float>(point.x_px) - x_px, static_cast<float>(point.y_px) - y_px);
    if (distance_px < best_distance_px) {
      best_distance_px = distance_px;
      best = i;
    }
  }
  REQUIRE(best_distance_px < 3.0F);
  return landmarks[best];
}

TEST_CASE("local views are stable under 1 px shifts of the scene and differ between structures") {
  auto extractor = std::make_unique<LandmarkExtractor>();
  BoundedVector<Landmark, kMaxLandmarksPerImage> landmarks;
  extractor->extract(*blob_scene(0.0F, 0.0F), 0.0F, 0.0F, landmarks);
  // Measured: the blob's strongest point is at (57, 58), the rectangle's corner at (100, 90).
  const Landmark reference = landmark_near(*extractor, landmarks, 57.0F, 58.0F);
  const Landmark corner = landmark_near(*extractor, landmarks, 100.0F, 90.0F);
  // Measured 0.736: the corner's view is half dark, half bright; the blob's is a bright centre on dark.
  CHECK(local_view_similarity(reference.view, corner.view) < 0.8F);

  // 1 px in several directions, most of them off the pixel grid, so the scene is resampled, not just moved.
  // Measured similarities: 0 deg 1.000, 30 deg 0.981, 45 deg 0.979, 100 deg 0.990, 200 deg 0.972, 300 deg 0.977.
  for (const float direction_deg : {0.0F, 30.0F, 45.0F, 100.0F, 200.0F, 300.0F}) {
    const float direction_rad = direction_deg * kPi / 180.0F;
    const float dx_px = std::cos(direction_rad);
    const float dy_px = std::sin(direction_rad);
    extractor->extract(*blob_scene(dx_px, dy_px), 0.0F, 0.0F, landmarks);
    const Landmark& shifted = landmark_near(*extractor, landmarks, 57.0F + dx_px, 58.0F + dy_px);
    INFO("shift direction " << direction_deg << " deg");
    CHECK(local_view_similarity(reference.view, shifted.view) > 0.9F);
  }
}

}  // namespace
}  // namespace leash
