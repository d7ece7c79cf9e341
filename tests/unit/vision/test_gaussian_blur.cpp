#include <catch2/catch.hpp>

#include <memory>
#include <numeric>

#include "firmware/vision/gaussian_blur.hpp"

namespace leash {
namespace {

struct Images {
  FloatImage input;
  FloatImage scratch;
  FloatImage output;
};

TEST_CASE("gaussian_blur keeps a constant image constant including the borders") {
  auto images = std::make_unique<Images>();
  images->input.values.fill(0.3F);
  gaussian_blur(images->input, 2.5F, images->scratch, images->output);
  for (const float value : images->output.values) REQUIRE(value == Approx(0.3F));
}

TEST_CASE("gaussian_blur of an impulse is the normalised Gaussian") {
  auto images = std::make_unique<Images>();
  images->input.at(80, 60) = 1.0F;
  gaussian_blur(images->input, 1.0F, images->scratch, images->output);
  const FloatImage& out = images->output;
  // Kernel out to 3 sigma: w(i) = exp(-i^2 / 2) / (1 + 2 (e^-0.5 + e^-2 + e^-4.5)) = exp(-i^2 / 2) / 2.505950.
  const float w0 = 1.0F / 2.505950F;
  const float w1 = 0.6065307F / 2.505950F;
  CHECK(out.at(80, 60) == Approx(w0 * w0));
  CHECK(out.at(81, 60) == Approx(w1 * w0));
  CHECK(out.at(79, 61) == Approx(w1 * w1));
  CHECK(out.at(84, 60) == 0.0F);  // beyond 3 sigma
  CHECK(std::accumulate(out.values.begin(), out.values.end(), 0.0F) == Approx(1.0F));
}

TEST_CASE("gaussian_blur may write over its input and copies for sigma 0") {
  auto images = std::make_unique<Images>();
  images->input.at(10, 10) = 1.0F;
  images->output = images->input;
  gaussian_blur(images->output, 1.0F, images->scratch, images->output);
  CHECK(images->output.at(10, 10) == Approx(0.159241F));  // w0^2 from the impulse case

  gaussian_blur(images->input, 0.0F, images->scratch, images->output);
  CHECK(images->output.values == images->input.values);
}

}  // namespace
}  // namespace leash
