#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "firmware/common/angles.hpp"
#include "firmware/vision/azimuth.hpp"
#include "firmware/vision/landmark_extractor.hpp"
#include "tests/support/synthetic_images.hpp"

namespace leash {
namespace {

constexpr float kAzimuthBin_rad = kTwoPi / 72.0F;
constexpr float kHalfFieldOfView_rad = GrayImage::kHorizontalFieldOfView_rad / 2.0F;

float degrees(float angle_deg) { return angle_deg * kPi / 180.0F; }

/// The pinhole model written out independently of the code under test, in double precision.
float expected_azimuth_rad(double x_px, double heading_deg, double pan_deg) {
  const double pi = 3.14159265358979323846;
  const double focal_px = 80.0 / std::tan(35.0 * pi / 180.0);
  const double azimuth_deg = heading_deg + pan_deg - std::atan((x_px - 79.5) / focal_px) * 180.0 / pi;
  return static_cast<float>(std::fmod(azimuth_deg + 720.0, 360.0) * pi / 180.0);
}

TEST_CASE("pixel_azimuth_rad puts the optical centre at heading + pan and the image edges half the FOV aside") {
  const float heading_rad = degrees(100.0F);
  const float pan_rad = degrees(-30.0F);
  CHECK(pixel_azimuth_rad(79.5F, heading_rad, pan_rad) == Approx(degrees(70.0F)));
  // The outer edges of the first and last pixel columns are exactly half the field of view off the axis.
  CHECK(pixel_azimuth_rad(159.5F, heading_rad, pan_rad) == Approx(degrees(70.0F) - kHalfFieldOfView_rad));
  CHECK(pixel_azimuth_rad(-0.5F, heading_rad, pan_rad) == Approx(degrees(70.0F) + kHalfFieldOfView_rad));
  // Right of the centre is clockwise: a smaller angle.
  CHECK(pixel_azimuth_rad(100.0F, heading_rad, pan_rad) < pixel_azimuth_rad(60.0F, heading_rad, pan_rad));
}

TEST_CASE("pixel_azimuth_rad wraps into 0 .. 2 pi across north") {
  // 5 deg - atan(50.5 / 114.25) = 5 - 23.85 = -18.85 deg, i.e. 341.15 deg.
  const float below_zero = pixel_azimuth_rad(130.0F, degrees(10.0F), degrees(-5.0F));
  CHECK(below_zero == Approx(expected_azimuth_rad(130.0, 10.0, -5.0)));
  CHECK(below_zero == Approx(degrees(341.15F)).epsilon(1e-3));
  // 350 + 30 deg = 380 deg, plus atan(49.5 / 114.25) = 23.43 deg left of the centre: 43.43 deg.
  const float above_two_pi = pixel_azimuth_rad(30.0F, degrees(350.0F), degrees(30.0F));
  CHECK(above_two_pi == Approx(expected_azimuth_rad(30.0, 350.0, 30.0)));
  CHECK(above_two_pi == Approx(degrees(43.43F)).epsilon(1e-3));
}

TEST_CASE("a landmark's azimuth is within one azimuth bin of its true direction") {
  struct Case {
    int corner_column;  ///< the feature's corner lies between columns corner_column - 1 and corner_column
    double heading_deg;
    double pan_deg;
  };
  // True azimuths: 149.7 deg; 5 - 19.3 = -14.3 deg (wraps below 0); 380 + 23.6 deg (wraps above 2 pi); 30 deg.
  const Case cases[] = {{50, 90.0, 45.0}, {120, 5.0, 0.0}, {30, 350.0, 30.0}, {80, 200.0, -170.0}};
  auto extractor = std::make_unique<LandmarkExtractor>();
  BoundedVector<Landmark, kMaxLandmarksPerImage> landmarks;
  for (const Case& c : cases) {
    // A bright block reaching the right and bottom image borders: its top-left corner is the only structure.
    auto image = test::uniform_image(20);
    test::fill_rectangle(*image, c.corner_column, 50, GrayImage::kWidth_px, GrayImage::kHeight_px, 220);
    extractor->extract(*image, degrees(static_cast<float>(c.heading_deg)), degrees(static_cast<float>(c.pan_deg)),
                       landmarks);
    REQUIRE(landmarks.size() == 1);
    const float expected_rad = expected_azimuth_rad(c.corner_column - 0.5, c.heading_deg, c.pan_deg);
    INFO("corner column " << c.corner_column << ", heading " << c.heading_deg << ", pan " << c.pan_deg);
    CHECK(circular_distance(landmarks[0].azimuth_rad, expected_rad) < kAzimuthBin_rad);
    CHECK(landmarks[0].azimuth_rad >= 0.0F);
    CHECK(landmarks[0].azimuth_rad < kTwoPi);
  }
}

}  // namespace
}  // namespace leash
