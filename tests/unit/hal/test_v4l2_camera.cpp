// The webcam's way to the controller's GrayImage, on synthetic pictures (this machine has no /dev/video): colour
// to gray with BT.601 weights, the 4:3 crop about the centre, 4x4 area averaging, refusals; and a missing or
// wrong device is a clear error naming it.
#include <catch2/catch.hpp>

#include <opencv2/core.hpp>

#include "hal/linux/gray_conversion.hpp"
#include "hal/linux/v4l2_camera.hpp"
#include "tests/support/fake_devices.hpp"

using namespace leash;

TEST_CASE("A uniform colour picture becomes its BT.601 gray level") {
  // B, G, R = 40, 200, 100: 0.114 * 40 + 0.587 * 200 + 0.299 * 100 = 151.96.
  const cv::Mat picture(480, 640, CV_8UC3, cv::Scalar(40, 200, 100));
  GrayImage image;
  REQUIRE(hal::to_gray_image(picture, image).empty());
  CHECK(image.at(0, 0) == 152);
  CHECK(image.at(159, 119) == 152);
  CHECK(image.at(80, 60) == 152);
}

TEST_CASE("A 640x480 gray picture is averaged over 4x4 blocks") {
  cv::Mat picture(480, 640, CV_8UC1);
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) picture.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>((x % 4) * 10 + y / 4);
  }
  GrayImage image;
  REQUIRE(hal::to_gray_image(picture, image).empty());
  // Each 4x4 block holds x % 4 = 0..3 (mean 15) over one value of y / 4.
  CHECK(image.at(0, 0) == 15);
  CHECK(image.at(10, 7) == 15 + 7);
  CHECK(image.at(159, 119) == 15 + 119);
}

TEST_CASE("A wide picture is cropped about its centre to 4:3 before shrinking") {
  // 1280x720: the 960x720 middle is kept (columns 160..1119), dark outside, bright inside.
  cv::Mat picture(720, 1280, CV_8UC1, cv::Scalar(0));
  picture(cv::Rect(160, 0, 960, 720)).setTo(cv::Scalar(200));
  GrayImage image;
  REQUIRE(hal::to_gray_image(picture, image).empty());
  CHECK(image.at(0, 60) == 200);
  CHECK(image.at(159, 60) == 200);
  CHECK(image.at(80, 0) == 200);
}

TEST_CASE("A BGRA picture converts like its BGR colour") {
  const cv::Mat picture(240, 320, CV_8UC4, cv::Scalar(40, 200, 100, 255));
  GrayImage image;
  REQUIRE(hal::to_gray_image(picture, image).empty());
  CHECK(image.at(5, 5) == 152);
}

TEST_CASE("Pictures that cannot become a GrayImage are refused and leave the image as it was") {
  GrayImage image;
  image.pixels.fill(7);
  CHECK(hal::to_gray_image(cv::Mat(), image) == "empty picture");
  CHECK(hal::to_gray_image(cv::Mat(120, 160, CV_16UC1, cv::Scalar(1)), image) == "not an 8-bit picture");
  CHECK(hal::to_gray_image(cv::Mat(100, 100, CV_8UC1, cv::Scalar(1)), image) == "picture 100x100 is smaller than 160x120");
  CHECK(hal::to_gray_image(cv::Mat(480, 640, CV_8UC2, cv::Scalar(1, 1)), image) == "unsupported channel count 2");
  CHECK(image.at(0, 0) == 7);
  CHECK(image.at(159, 119) == 7);
}

TEST_CASE("A missing camera device is a clear error naming it, and the camera gives no frame") {
  test::FakeClock clock;
  test::FakePanServo pan_servo;
  hal::V4l2Camera camera("/dev/video-leash-missing", clock);
  camera.attach_pan_servo(pan_servo);
  CHECK(camera.open() == "camera /dev/video-leash-missing: no such device");
  const Sample<CameraFrame> frame = camera.read();
  CHECK(frame.status == SampleStatus::stale);
  CHECK(frame.value.image == nullptr);
}

TEST_CASE("A path that is not a video device is refused") {
  test::FakeClock clock;
  test::FakePanServo pan_servo;
  hal::V4l2Camera regular("/etc/passwd", clock);
  regular.attach_pan_servo(pan_servo);
  CHECK(regular.open() == "camera /etc/passwd: not a video device (not a character device)");
  hal::V4l2Camera null_device("/dev/null", clock);
  null_device.attach_pan_servo(pan_servo);
  CHECK(null_device.open() == "camera /dev/null: V4L2 capture cannot open it");
  hal::V4l2Camera unattached("/dev/null", clock);
  CHECK(unattached.open() == "camera /dev/null: no pan servo attached");
}
