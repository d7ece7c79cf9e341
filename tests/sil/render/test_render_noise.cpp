// The renderer's sensor noise: seeded, so a run is repeatable bit for bit, and of the documented strength.
#include <catch2/catch.hpp>

#include <cmath>

#include "firmware/io/gray_image.hpp"
#include "sim/physics/bullet_scene.hpp"
#include "sim/render/camera_renderer.hpp"
#include "tests/sil/render/render_worlds.hpp"

using namespace leash;

namespace {

const sim::CameraPose kPose{2.2F, 2.5F, sim::kCameraMountHeight_m, 1.55F};

}  // namespace

TEST_CASE("Renderer noise: the same pose and seed give the same image, another seed another image") {
  const test::PosterFile poster;
  const sim::BulletScene scene(test::fig4_like_room(poster));
  sim::CameraRenderer renderer(scene);
  GrayImage first;
  GrayImage again;
  GrayImage other_seed;
  renderer.render(kPose, first, 7);
  renderer.render(kPose, again, 7);
  renderer.render(kPose, other_seed, 8);
  CHECK(first.pixels == again.pixels);
  CHECK(first.pixels != other_seed.pixels);

  // A second renderer on a second scene of the same world: nothing carries over from earlier renders.
  const sim::BulletScene other_scene(test::fig4_like_room(poster));
  sim::CameraRenderer other_renderer(other_scene);
  GrayImage fresh;
  other_renderer.render(kPose, fresh, 7);
  CHECK(first.pixels == fresh.pixels);
}

TEST_CASE("Renderer noise: zero mean, the configured standard deviation, independent of the scene") {
  const test::PosterFile poster;
  const sim::BulletScene scene(test::fig4_like_room(poster));
  sim::CameraRenderer clean_renderer(scene, test::noiseless());
  sim::CameraRenderer noisy_renderer(scene);  // default sigma: 2 gray levels
  GrayImage clean;
  clean_renderer.render(kPose, clean, 1);

  double sum = 0.0;
  double sum_of_squares = 0.0;
  int count = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    GrayImage noisy;
    noisy_renderer.render(kPose, noisy, seed);
    for (std::size_t i = 0; i < clean.pixels.size(); ++i) {
      // Away from black and white, where clamping to 0 .. 255 would cut the noise.
      if (clean.pixels[i] < 10 || clean.pixels[i] > 245) continue;
      const double difference = static_cast<double>(noisy.pixels[i]) - static_cast<double>(clean.pixels[i]);
      sum += difference;
      sum_of_squares += difference * difference;
      ++count;
    }
  }
  REQUIRE(count > 50000);
  const double mean = sum / count;
  // Rounding to whole gray levels adds a uniform error of variance 1/12.
  const double sigma = std::sqrt(sum_of_squares / count - mean * mean - 1.0 / 12.0);
  CHECK(std::abs(mean) < 0.05);
  CHECK(sigma == Approx(2.0).margin(0.05));
}
