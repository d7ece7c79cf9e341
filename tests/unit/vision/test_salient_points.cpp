#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include "firmware/vision/landmark_extractor.hpp"
#include "tests/support/synthetic_images.hpp"

namespace leash {
namespace {

/// The pinned positions and saliencies below were measured at the fine DoG scale (sigmas 1.0 / 2.5 px); the
/// defaults use a coarser one for repeatability on textured scenes (vision_parameters.hpp), checked at the end.
VisionParameters fine_scale() {
  VisionParameters parameters;
  parameters.dog_narrow_sigma_px = 1.0F;
  parameters.dog_wide_sigma_px = 2.5F;
  return parameters;
}

struct Corner {
  float x_px;
  float y_px;
};

/// The outline corners of the rectangle [x_begin, x_end) x [y_begin, y_end), in pixel-centre coordinates.
void add_rectangle_corners(std::vector<Corner>& corners, int x_begin, int y_begin, int x_end, int y_end) {
  const float left = static_cast<float>(x_begin) - 0.5F;
  const float right = static_cast<float>(x_end) - 0.5F;
  const float top = static_cast<float>(y_begin) - 0.5F;
  const float bottom = static_cast<float>(y_end) - 0.5F;
  corners.insert(corners.end(), {{left, top}, {right, top}, {left, bottom}, {right, bottom}});
}

float distance_px(const SalientPoint& point, const Corner& corner) {
  return std::hypot(static_cast<float>(point.x_px) - corner.x_px, static_cast<float>(point.y_px) - corner.y_px);
}

/// Every corner has a point within `tolerance_px` and every point is within `tolerance_px` of a corner.
void check_points_match_corners(const LandmarkExtractor& extractor, const std::vector<Corner>& corners,
                                float tolerance_px = 2.0F) {
  const auto& points = extractor.salient_points();
  for (const Corner& corner : corners) {
    const auto nearest = std::min_element(points.begin(), points.end(), [&](const auto& a, const auto& b) {
      return distance_px(a, corner) < distance_px(b, corner);
    });
    REQUIRE(nearest != points.end());
    CHECK(distance_px(*nearest, corner) <= tolerance_px);
  }
  for (const SalientPoint& point : points) {
    float nearest_px = 1e9F;
    for (const Corner& corner : corners) nearest_px = std::min(nearest_px, distance_px(point, corner));
    CHECK(nearest_px <= tolerance_px);
  }
}

/// Runs `extractor` on the rectangle [40, 120) x [30, 90) at `level` on a `background` image; returns its corners.
std::vector<Corner> extract_rectangle(LandmarkExtractor& extractor, std::uint8_t background, std::uint8_t level) {
  auto image = test::uniform_image(background);
  test::fill_rectangle(*image, 40, 30, 120, 90, level);
  BoundedVector<Landmark, kMaxLandmarksPerImage> landmarks;
  extractor.extract(*image, 0.0F, 0.0F, landmarks);
  std::vector<Corner> corners;
  add_rectangle_corners(corners, 40, 30, 120, 90);
  return corners;
}

TEST_CASE("a bright rectangle gives one salient point at each corner and none elsewhere") {
  auto extractor = std::make_unique<LandmarkExtractor>(fine_scale());
  const std::vector<Corner> corners = extract_rectangle(*extractor, 0, 200);
  CHECK(extractor->salient_points().size() == 4);  // the straight edges are exact plateaus: no points there
  check_points_match_corners(*extractor, corners);
  // Measured: each corner responds with 0.156, about 0.2 of the 200 / 255 contrast.
  for (const SalientPoint& point : extractor->salient_points()) CHECK(point.saliency == Approx(0.156F).epsilon(0.01));
}

TEST_CASE("a dark rectangle on a bright background gives the same corners") {
  auto extractor = std::make_unique<LandmarkExtractor>(fine_scale());
  const std::vector<Corner> corners = extract_rectangle(*extractor, 255, 0);
  CHECK(extractor->salient_points().size() == 4);
  check_points_match_corners(*extractor, corners);
}

TEST_CASE("three squares of different contrast give their twelve corners brightest first") {
  auto extractor = std::make_unique<LandmarkExtractor>(fine_scale());
  auto image = test::uniform_image(0);
  test::fill_rectangle(*image, 30, 30, 46, 46, 220);
  test::fill_rectangle(*image, 70, 50, 86, 66, 160);
  test::fill_rectangle(*image, 110, 35, 128, 53, 255);
  BoundedVector<Landmark, kMaxLandmarksPerImage> landmarks;
  extractor->extract(*image, 0.0F, 0.0F, landmarks);

  std::vector<Corner> corners;
  add_rectangle_corners(corners, 30, 30, 46, 46);
  add_rectangle_corners(corners, 70, 50, 86, 66);
  add_rectangle_corners(corners, 110, 35, 128, 53);
  CHECK(extractor->salient_points().size() == 12);
  check_points_match_corners(*extractor, corners);
  // The 255 square's corners rank first, the 160 square's last.
  CHECK(extractor->salient_points()[0].x_px >= 110);
  CHECK(extractor->salient_points()[11].x_px < 90);
  CHECK(extractor->salient_points()[11].x_px >= 70);
}

TEST_CASE("flat images give no salient point") {
  auto extractor = std::make_unique<LandmarkExtractor>(fine_scale());
  BoundedVector<Landmark, kMaxLandmarksPerImage> landmarks;
  for (const std::uint8_t level : {0, 128, 255}) {
    extractor->extract(*test::uniform_image(level), 0.0F, 0.0F, landmarks);
    CHECK(extractor->salient_points().empty());
    CHECK(landmarks.empty());
  }
}

TEST_CASE("sensor noise gives no salient point of its own") {
  auto extractor = std::make_unique<LandmarkExtractor>(fine_scale());
  BoundedVector<Landmark, kMaxLandmarksPerImage> landmarks;
  auto noisy = test::uniform_image(128);
  test::add_uniform_noise(*noisy, 31U, 7);
  extractor->extract(*noisy, 0.0F, 0.0F, landmarks);
  CHECK(landmarks.empty());

  // The same noise on a 60-level rectangle scatters DoG maxima along its edges; the edge test removes them.
  // Measured over seeds 1..20: no point away from a corner; 78 of the 80 corners found (seeds 5 and 11 each lose
  // one, whose DoG peak the noise flattened into an edge-like shape).
  std::vector<Corner> corners;
  add_rectangle_corners(corners, 40, 30, 120, 90);
  int corners_found = 0;
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    auto rectangle = test::uniform_image(100);
    test::fill_rectangle(*rectangle, 40, 30, 120, 90, 160);
    test::add_uniform_noise(*rectangle, seed, 7);
    extractor->extract(*rectangle, 0.0F, 0.0F, landmarks);
    INFO("seed " << seed);
    for (const SalientPoint& point : extractor->salient_points()) {
      float nearest_px = 1e9F;
      for (const Corner& corner : corners) nearest_px = std::min(nearest_px, distance_px(point, corner));
      CHECK(nearest_px <= 2.0F);
      if (nearest_px <= 2.0F) ++corners_found;
    }
  }
  CHECK(corners_found >= 76);
}

TEST_CASE("slanted straight edges give no salient point") {
  auto extractor = std::make_unique<LandmarkExtractor>(fine_scale());
  BoundedVector<Landmark, kMaxLandmarksPerImage> landmarks;
  // Aliasing makes the DoG ripple along a slanted edge: without the edge test these two slopes give 7 and 8
  // points (measured).
  for (const float slope : {0.27F, 2.3F}) {
    auto image = test::uniform_image(30);
    for (int y = 0; y < GrayImage::kHeight_px; ++y) {
      for (int x = 0; x < GrayImage::kWidth_px; ++x) {
        if (static_cast<float>(y - 60) > slope * static_cast<float>(x - 80)) image->at(x, y) = 200;
      }
    }
    extractor->extract(*image, 0.0F, 0.0F, landmarks);
    INFO("slope " << slope);
    CHECK(landmarks.empty());
  }
}

TEST_CASE("corners nearer the border than the outer log-polar radius are not candidates") {
  auto extractor = std::make_unique<LandmarkExtractor>(fine_scale());
  auto image = test::uniform_image(0);
  // Top-left corner 10 px from the border, bottom-right one at (99.5, 79.5), well inside.
  test::fill_rectangle(*image, 10, 10, 100, 80, 200);
  BoundedVector<Landmark, kMaxLandmarksPerImage> landmarks;
  extractor->extract(*image, 0.0F, 0.0F, landmarks);
  REQUIRE(extractor->salient_points().size() == 1);
  CHECK(extractor->salient_points()[0].x_px == 99);
  CHECK(extractor->salient_points()[0].y_px == 79);

  auto busy = test::random_rectangles_image(12345U, 120);
  extractor->extract(*busy, 0.0F, 0.0F, landmarks);
  REQUIRE(!extractor->salient_points().empty());
  for (const SalientPoint& point : extractor->salient_points()) {
    CHECK(point.x_px >= 21);
    CHECK(point.x_px <= GrayImage::kWidth_px - 1 - 21);
    CHECK(point.y_px >= 21);
    CHECK(point.y_px <= GrayImage::kHeight_px - 1 - 21);
  }
}

TEST_CASE("salient points are further apart than the suppression radius") {
  auto extractor = std::make_unique<LandmarkExtractor>(fine_scale());
  BoundedVector<Landmark, kMaxLandmarksPerImage> landmarks;
  extractor->extract(*test::random_rectangles_image(777U, 120), 0.0F, 0.0F, landmarks);
  const auto& points = extractor->salient_points();
  REQUIRE(points.size() >= 8);
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      const int chebyshev_px =
          std::max(std::abs(points[i].x_px - points[j].x_px), std::abs(points[i].y_px - points[j].y_px));
      CHECK(chebyshev_px > extractor->parameters().nms_radius_px);
    }
  }
}

TEST_CASE("the saliency threshold drops low-contrast corners") {
  auto extractor = std::make_unique<LandmarkExtractor>(fine_scale());
  BoundedVector<Landmark, kMaxLandmarksPerImage> landmarks;
  // Corners respond with about 0.2 of the contrast: 10 gray levels give 0.008 < 0.02, 40 give 0.031 > 0.02.
  auto faint = test::uniform_image(100);
  test::fill_rectangle(*faint, 40, 30, 120, 90, 110);
  extractor->extract(*faint, 0.0F, 0.0F, landmarks);
  CHECK(landmarks.empty());

  auto visible = test::uniform_image(100);
  test::fill_rectangle(*visible, 40, 30, 120, 90, 140);
  extractor->extract(*visible, 0.0F, 0.0F, landmarks);
  CHECK(landmarks.size() == 4);
}

}  // namespace
TEST_CASE("at the default, coarser scale the rectangle's corners are still found, within 3 px") {
  auto extractor = std::make_unique<LandmarkExtractor>();
  const std::vector<Corner> corners = extract_rectangle(*extractor, 0, 200);
  CHECK(extractor->salient_points().size() == 4);
  check_points_match_corners(*extractor, corners, 3.0F);
}

}  // namespace leash
