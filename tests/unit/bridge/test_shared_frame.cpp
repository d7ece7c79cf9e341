// The camera's frame file between the CAN bridge and the controller side: each frame is delivered once with its
// stamp and pan angle, a missing or foreign file reads fault, and a restarted bridge's new file is picked up.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "hal/linux/shared_frame.hpp"
#include "hal/linux/shared_frame_camera.hpp"
#include "tests/support/fake_devices.hpp"

namespace {

using leash::GrayImage;
using leash::SampleStatus;
using leash::hal::SharedFrameCamera;
using leash::hal::SharedFrameWriter;

std::string frame_path(const std::string& name) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("leash-frames-" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  const std::filesystem::path path = folder / name;
  std::filesystem::remove(path);
  return path.string();
}

std::unique_ptr<GrayImage> image_with(std::uint8_t first, std::uint8_t step) {
  auto image = std::make_unique<GrayImage>();
  for (std::size_t i = 0; i < image->pixels.size(); ++i) image->pixels[i] = static_cast<std::uint8_t>(first + step * i);
  return image;
}

}  // namespace

TEST_CASE("A published frame is delivered once with its stamp and pan angle, then reads stale") {
  leash::test::FakeClock clock;
  const std::string path = frame_path("once");
  SharedFrameWriter writer(path);
  SharedFrameCamera camera(path, clock);

  clock.time_s = 1.0;
  CHECK(camera.read().status == SampleStatus::stale);  // the file exists, nothing written yet

  const auto first = image_with(3, 7);
  writer.publish(*first, 0.25F, 12.5);
  const auto frame = camera.read();
  REQUIRE(frame.status == SampleStatus::ok);
  REQUIRE(frame.value.image != nullptr);
  CHECK(frame.value.image->pixels == first->pixels);
  CHECK(frame.stamp_s == 12.5);
  CHECK(frame.value.pan_angle_rad == 0.25F);

  const auto again = camera.read();
  CHECK(again.status == SampleStatus::stale);
  CHECK(again.value.image == nullptr);

  const auto second = image_with(200, 1);
  writer.publish(*second, -1.0F, 12.6);
  const auto next = camera.read();
  REQUIRE(next.status == SampleStatus::ok);
  CHECK(next.value.image->pixels == second->pixels);
  CHECK(next.stamp_s == 12.6);
  CHECK(camera.counters().delivered == 2);
  CHECK(writer.published() == 2);
}

TEST_CASE("A missing frame file reads fault until the bridge creates it") {
  leash::test::FakeClock clock;
  const std::string path = frame_path("missing");
  SharedFrameCamera camera(path, clock);
  clock.time_s = 3.0;
  const auto missing = camera.read();
  CHECK(missing.status == SampleStatus::fault);
  CHECK(missing.stamp_s == 3.0);
  CHECK(camera.problem().find(path) != std::string::npos);
  CHECK(camera.counters().missing == 1);

  SharedFrameWriter writer(path);
  writer.publish(*image_with(1, 1), 0.0F, 3.1);
  const auto frame = camera.read();
  CHECK(frame.status == SampleStatus::ok);
  CHECK(camera.problem().empty());
}

TEST_CASE("A file that is not a frame file reads fault and is named") {
  leash::test::FakeClock clock;
  const std::string path = frame_path("foreign");
  std::ofstream(path) << "not a frame file";
  SharedFrameCamera camera(path, clock);
  CHECK(camera.read().status == SampleStatus::fault);
  CHECK(camera.problem().find("not a leash frame file") != std::string::npos);
}

TEST_CASE("A restarted bridge's new frame file is found once the old one has been quiet") {
  leash::test::FakeClock clock;
  const std::string path = frame_path("restart");
  SharedFrameCamera camera(path, clock, 1.0);
  auto writer = std::make_unique<SharedFrameWriter>(path);
  writer->publish(*image_with(10, 1), 0.0F, 0.5);
  clock.time_s = 0.5;
  REQUIRE(camera.read().status == SampleStatus::ok);

  writer = std::make_unique<SharedFrameWriter>(path);  // the old file stays mapped, whole, until it is dropped
  const auto fresh = image_with(99, 3);
  writer->publish(*fresh, 0.5F, 2.0);
  clock.time_s = 1.0;
  CHECK(camera.read().status == SampleStatus::stale);  // still the old, quiet file
  clock.time_s = 2.0;
  CHECK(camera.read().status == SampleStatus::stale);  // quiet for over recheck_s: the new file is noticed
  const auto frame = camera.read();
  REQUIRE(frame.status == SampleStatus::ok);
  CHECK(frame.value.image->pixels == fresh->pixels);
  CHECK(frame.stamp_s == 2.0);
}
