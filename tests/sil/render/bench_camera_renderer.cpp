// Benchmark (prints numbers; asserts nothing about time): one 160 x 120 render of the Fig. 4-like room, with and
// without noise, over poses spread through the room and full pan sweeps. The budget it is read against: the
// whole simulation at >= 100x real time with about 6 images per sim second leaves 10 ms of wall time per sim
// second for everything, so a render should stay well under 1 ms.
//
//   bench_camera_renderer [--renders N]

#include <chrono>
#include <cstdio>
#include <vector>

#include <CLI/CLI.hpp>

#include "firmware/common/angles.hpp"
#include "firmware/io/gray_image.hpp"
#include "sim/physics/bullet_scene.hpp"
#include "sim/render/camera_renderer.hpp"
#include "tests/sil/render/render_worlds.hpp"
#include "tests/support/percentiles.hpp"

namespace {

using namespace leash;
using Clock = std::chrono::steady_clock;

constexpr double kImagesPerSimSecond = 6.0;
constexpr double kWallBudgetPerSimSecond_us = 1e6 / 100.0;  // 100x real time

/// Poses on a 3 x 3 grid in the room, 8 pan directions at each.
std::vector<sim::CameraPose> bench_poses() {
  std::vector<sim::CameraPose> poses;
  for (const float x_m : {1.5F, 3.0F, 4.5F}) {
    for (const float y_m : {1.5F, 3.0F, 4.5F}) {
      for (int k = 0; k < 8; ++k) poses.push_back({x_m, y_m, sim::kCameraMountHeight_m, static_cast<float>(k) * kTwoPi / 8});
    }
  }
  return poses;
}

void run(const char* what, sim::CameraRenderer& renderer, int renders) {
  const std::vector<sim::CameraPose> poses = bench_poses();
  GrayImage image;
  std::vector<double> samples_us;
  samples_us.reserve(static_cast<std::size_t>(renders));
  unsigned checksum = 0;  // read, so the renders cannot be optimised away
  for (int i = 0; i < renders; ++i) {
    const auto start = Clock::now();
    renderer.render(poses[static_cast<std::size_t>(i) % poses.size()], image, static_cast<std::uint64_t>(i));
    samples_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    checksum += image.pixels[static_cast<std::size_t>(i) % image.pixels.size()];
  }
  const test::Percentiles timing = test::percentiles(samples_us);
  const double median_us = timing.median;
  const double p99_us = timing.p99;
  std::printf("%-22s n=%5d  median %7.1f us  p99 %7.1f us  %7.0f renders/s  camera share of the 100x budget %5.1f %%"
              "  (checksum %u)\n",
              what, renders, median_us, p99_us, 1e6 / median_us,
              100.0 * kImagesPerSimSecond * median_us / kWallBudgetPerSimSecond_us, checksum);
}

}  // namespace

int main(int argc, char** argv) {
  int renders = 5000;
  CLI::App app{"the camera renderer's cost per 160 x 120 image"};
  app.add_option("--renders", renders, "images per measurement")->check(CLI::Range(10, 1000000));
  CLI11_PARSE(app, argc, argv);
  const test::PosterFile poster;
  const sim::BulletScene scene(test::fig4_like_room(poster));
  sim::CameraRenderer clean(scene, test::noiseless());
  sim::CameraRenderer noisy(scene);
  std::printf("160 x 120 renders of the Fig. 4-like room (%zu pictures, %zu blocks)\n",
              scene.world().pictures.size(), scene.world().blocks.size());
  run("render, no noise", clean, renders);
  run("render, noise sigma 2", noisy, renders);
  return 0;
}
