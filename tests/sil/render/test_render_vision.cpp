// The controller's own vision on rendered images: it finds salient points in the Fig. 4-like room, and the
// azimuth it computes for a picture's corner is the true bearing of that corner, so the renderer and the
// firmware agree on the camera's geometry (pixel columns, heading, pan).
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "firmware/common/angles.hpp"
#include "firmware/io/gray_image.hpp"
#include "firmware/vision/landmark_extractor.hpp"
#include "sim/physics/bullet_scene.hpp"
#include "sim/render/camera_renderer.hpp"
#include "tests/sil/render/render_worlds.hpp"

using namespace leash;

namespace {

/// One azimuth neuron of the place cells' 72: the resolution the "where" of a landmark is used at.
constexpr float kAzimuthBin_rad = kTwoPi / 72.0F;

struct View {
  float heading_rad;  ///< the robot's, as the compass would read it (noise-free here)
  float pan_rad;
  float x_m;
  float y_m;
};

}  // namespace

TEST_CASE("Rendered vision: the firmware finds salient points all around the Fig. 4-like room") {
  const test::PosterFile poster;
  const sim::BulletScene scene(test::fig4_like_room(poster));
  sim::CameraRenderer renderer(scene);
  const auto extractor = std::make_unique<LandmarkExtractor>();
  BoundedVector<Landmark, kMaxLandmarksPerImage> landmarks;
  // From the start pose, one view per 45 degrees of pan: every one sees pictures, blocks, wall corners.
  for (int k = 0; k < 8; ++k) {
    const float pan_rad = wrap_to_pi(static_cast<float>(k) * kTwoPi / 8.0F);
    CAPTURE(pan_rad);
    GrayImage image;
    renderer.render({3.0F, 3.0F, sim::kCameraMountHeight_m, kPi / 2.0F + pan_rad}, image, static_cast<std::uint64_t>(k));
    extractor->extract(image, kPi / 2.0F, pan_rad, landmarks);
    CHECK(landmarks.size() >= 10);  // of at most 16
  }
}

TEST_CASE("Rendered vision: the azimuth the firmware computes for a poster corner is the corner's true bearing") {
  // The flat poster on the north wall: x from 1.8 m to 2.6 m, 0.5 m to 1.0 m above the floor.
  const test::PosterFile poster;
  const sim::BulletScene scene(test::fig4_like_room(poster));
  sim::CameraRenderer renderer(scene);
  const auto extractor = std::make_unique<LandmarkExtractor>();
  const float focal_px = GrayImage::focal_length_px();
  constexpr float kCentreY_px = (GrayImage::kHeight_px - 1) / 2.0F;

  // Seen from different places, with the pan turned both ways, so heading and pan must both enter right.
  const View views[] = {{1.20F, 0.35F, 2.2F, 2.5F}, {2.10F, -0.45F, 2.9F, 3.2F}, {0.40F, 1.10F, 1.6F, 2.0F}};
  for (const View& view : views) {
    CAPTURE(view.x_m, view.y_m, view.heading_rad, view.pan_rad);
    const float yaw_rad = view.heading_rad + view.pan_rad;
    GrayImage image;
    renderer.render({view.x_m, view.y_m, sim::kCameraMountHeight_m, yaw_rad}, image, 3);
    BoundedVector<Landmark, kMaxLandmarksPerImage> landmarks;
    extractor->extract(image, view.heading_rad, view.pan_rad, landmarks);
    const auto& points = extractor->salient_points();
    REQUIRE(points.size() == landmarks.size());

    for (const float corner_x_m : {1.8F, 2.6F}) {
      for (const float corner_z_m : {0.5F, 1.0F}) {
        CAPTURE(corner_x_m, corner_z_m);
        const float dx_m = corner_x_m - view.x_m;
        const float dy_m = 6.0F - view.y_m;
        const float bearing_rad = wrap_to_two_pi(std::atan2(dy_m, dx_m));
        // The corner's row, from its depth along the optical axis: only points at that height are candidates.
        const float depth_m = std::hypot(dx_m, dy_m) * std::cos(bearing_rad - yaw_rad);
        const float row_px = kCentreY_px - (corner_z_m - sim::kCameraMountHeight_m) * focal_px / depth_m;
        float best_error_rad = kPi;
        for (std::size_t i = 0; i < landmarks.size(); ++i) {
          if (std::abs(static_cast<float>(points[i].y_px) - row_px) > 3.0F) continue;
          best_error_rad = std::min(best_error_rad, circular_distance(landmarks[i].azimuth_rad, bearing_rad));
        }
        CHECK(best_error_rad < kAzimuthBin_rad);
      }
    }
  }
}
