// The camera hand-over rule (hal/camera.hpp): each exposure is ok once, then stale until the next.
#include <catch2/catch.hpp>

#include "hal/camera_frame_latch.hpp"

using namespace leash;
using leash::hal::CameraFrameLatch;

TEST_CASE("Camera frame latch: nothing to deliver before the first exposure") {
  CameraFrameLatch latch;
  const Sample<CameraFrame> frame = latch.take();
  CHECK(frame.status == SampleStatus::stale);
  CHECK(frame.value.image == nullptr);
}

TEST_CASE("Camera frame latch: a frame is delivered once, then stale with its stamp and pan kept") {
  const GrayImage image;
  CameraFrameLatch latch;
  latch.expose(image, 1.05F, 3.25);

  const Sample<CameraFrame> first = latch.take();
  CHECK(first.status == SampleStatus::ok);
  CHECK(first.value.image == &image);
  CHECK(first.value.pan_angle_rad == 1.05F);
  CHECK(first.stamp_s == 3.25);

  const Sample<CameraFrame> second = latch.take();
  CHECK(second.status == SampleStatus::stale);
  CHECK(second.value.image == nullptr);
  CHECK(second.value.pan_angle_rad == 1.05F);
  CHECK(second.stamp_s == 3.25);
  CHECK(latch.take().status == SampleStatus::stale);
}

TEST_CASE("Camera frame latch: the next exposure is delivered once more") {
  const GrayImage first_image;
  const GrayImage second_image;
  CameraFrameLatch latch;
  latch.expose(first_image, 0.0F, 1.0);
  latch.take();
  latch.expose(second_image, 2.1F, 2.0);

  const Sample<CameraFrame> frame = latch.take();
  CHECK(frame.status == SampleStatus::ok);
  CHECK(frame.value.image == &second_image);
  CHECK(frame.value.pan_angle_rad == 2.1F);
  CHECK(frame.stamp_s == 2.0);
  CHECK(latch.take().status == SampleStatus::stale);
}

TEST_CASE("Camera frame latch: a frame not taken in time is superseded, not queued") {
  const GrayImage old_image;
  const GrayImage new_image;
  CameraFrameLatch latch;
  latch.expose(old_image, 0.0F, 1.0);
  latch.expose(new_image, 1.05F, 1.2);

  const Sample<CameraFrame> frame = latch.take();
  CHECK(frame.value.image == &new_image);
  CHECK(frame.stamp_s == 1.2);
  CHECK(latch.take().status == SampleStatus::stale);
}
