// The simulated camera as the controller sees it: frames at the frame rate of sim time, none while the pan servo
// moves, each delivered once, with the pan angle and the view of the instant it was exposed.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "firmware/io/gray_image.hpp"
#include "sim/devices/sim_camera.hpp"
#include "sim/devices/sim_clock.hpp"
#include "sim/physics/bullet_scene.hpp"
#include "sim/render/camera_renderer.hpp"
#include "tests/sil/render/render_worlds.hpp"

using namespace leash;

namespace {

constexpr double kPhysicsStep_s = 0.005;  ///< 200 Hz, the lockstep runner's rate

/// A scene, a clock, a mount the test moves by hand, and the camera on them (noise-free, so that a delivered
/// frame can be compared with a direct render).
struct CameraRig {
  test::PosterFile poster;
  sim::BulletScene scene{test::fig4_like_room(poster)};
  sim::SimClock clock;
  sim::CameraMount mount{{3.0F, 3.0F, 1.5707964F}, {0.0F, false}};
  sim::SimCamera camera{scene, clock, [this] { return mount; }, parameters()};

  static sim::SimCameraParameters parameters() {
    sim::SimCameraParameters parameters;
    parameters.optics = test::noiseless();
    return parameters;
  }

  /// One physics step, then the camera's turn, as the lockstep runner does it.
  void step() {
    clock.advance(kPhysicsStep_s);
    camera.step();
  }
};

}  // namespace

TEST_CASE("Sim camera: 15 frames per second of sim time, each delivered once") {
  CameraRig rig;
  std::vector<double> stamps_s;
  rig.camera.step();  // t = 0: the first exposure is due
  for (int k = 0; k < 390; ++k) {  // 1.95 s; the controller reads every 10 ms
    if (k % 2 == 0) {
      const Sample<CameraFrame> frame = rig.camera.read();
      if (frame.ok()) {
        REQUIRE(frame.value.image != nullptr);
        stamps_s.push_back(frame.stamp_s);
        // Read again at once: the same frame is not handed over twice.
        CHECK(rig.camera.read().status == SampleStatus::stale);
      }
    }
    rig.step();
  }
  // Exposures due at k / 15 s for k = 0 .. 29, the last at 1.93 s.
  CHECK(stamps_s.size() == 30);
  CHECK(rig.camera.counters().exposed == 30);
  for (std::size_t i = 1; i < stamps_s.size(); ++i) {
    // Each a frame period after the last, to within a physics step.
    CHECK(stamps_s[i] - stamps_s[i - 1] == Approx(1.0 / 15.0).margin(kPhysicsStep_s + 1e-9));
  }
}

TEST_CASE("Sim camera: nothing is exposed while the pan servo moves, and a frame carries the pan of its exposure") {
  CameraRig rig;
  std::vector<Sample<CameraFrame>> frames;
  for (int k = 0; k < 300; ++k) {  // 1.5 s
    const double now_s = rig.clock.now_s();
    // At rest facing forward, then turning for 0.5 s, then at rest at 1 rad.
    const bool turning = now_s >= 0.5 && now_s < 1.0;
    rig.mount.pan = {now_s < 0.5 ? 0.0F : (turning ? static_cast<float>(2.0 * (now_s - 0.5)) : 1.0F), turning};
    rig.camera.step();
    const Sample<CameraFrame> frame = rig.camera.read();
    if (frame.ok()) frames.push_back(frame);
    rig.clock.advance(kPhysicsStep_s);
  }
  CHECK(rig.camera.counters().skipped_pan_moving > 0);
  CHECK(rig.camera.counters().skipped_pan_moving + rig.camera.counters().exposed == 23);  // k / 15 s < 1.5 s
  int before = 0;
  int after = 0;
  for (const Sample<CameraFrame>& frame : frames) {
    CAPTURE(frame.stamp_s);
    CHECK_FALSE((frame.stamp_s >= 0.5 && frame.stamp_s < 1.0));
    CHECK(frame.value.pan_angle_rad == (frame.stamp_s < 0.5 ? 0.0F : 1.0F));
    (frame.stamp_s < 0.5 ? before : after) += 1;
  }
  CHECK(before == 8);  // k / 15 s in [0, 0.5)
  CHECK(after == 8);   // in [1.0, 1.5)
}

TEST_CASE("Sim camera: the frame shows the view at exposure and stays unchanged while on loan") {
  CameraRig rig;
  sim::CameraRenderer renderer(rig.scene, test::noiseless());
  const auto expected_view = [&](float heading_rad, float pan_rad) {
    GrayImage image;
    renderer.render({3.0F, 3.0F, sim::kCameraMountHeight_m, heading_rad + pan_rad}, image, 1);
    return image;
  };

  rig.mount.pan.angle_rad = 0.6F;
  rig.camera.step();
  const Sample<CameraFrame> first = rig.camera.read();
  REQUIRE(first.ok());
  const GrayImage first_view = expected_view(1.5707964F, 0.6F);
  CHECK(first.value.image->pixels == first_view.pixels);

  // The controller still holds the first frame when the next exposure, from another heading, is made.
  rig.mount.robot.heading_rad = 0.3F;
  while (rig.camera.counters().exposed < 2) rig.step();
  CHECK(first.value.image->pixels == first_view.pixels);

  const Sample<CameraFrame> second = rig.camera.read();
  REQUIRE(second.ok());
  CHECK(second.value.image != first.value.image);
  CHECK(second.value.image->pixels == expected_view(0.3F, 0.6F).pixels);
}
