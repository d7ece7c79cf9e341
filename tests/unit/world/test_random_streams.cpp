// The simulator's one family of random generators (sim/world/splitmix64.hpp, sim/world/gaussian_noise.hpp): the
// same numbers from a seed everywhere, which the std:: distributions do not promise.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

#include "sim/world/gaussian_noise.hpp"
#include "sim/world/splitmix64.hpp"

using leash::sim::GaussianNoise;
using leash::sim::SplitMix64;

TEST_CASE("SplitMix64 gives the published sequence") {
  // The reference implementation (Vigna's splitmix64.c) from state 0.
  SplitMix64 bits(0);
  CHECK(bits.next() == 0xe220a8397b1dcdafULL);
  CHECK(bits.next() == 0x6e789e6aa1b965f4ULL);
  CHECK(bits.next() == 0x06c45d188009454fULL);
}

TEST_CASE("Gaussian noise has mean 0 and standard deviation 1, and a seed repeats it") {
  constexpr int kSamples = 200000;
  GaussianNoise noise(42);
  double sum = 0.0;
  double sum_squares = 0.0;
  int beyond_three = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double x = noise.next();
    sum += x;
    sum_squares += x * x;
    beyond_three += std::fabs(x) > 3.0 ? 1 : 0;
  }
  const double mean = sum / kSamples;
  // Standard errors: 1/sqrt(n) = 0.0022 for the mean, about 0.0032 for the variance.
  CHECK(std::fabs(mean) < 0.01);
  CHECK(std::fabs(sum_squares / kSamples - mean * mean - 1.0) < 0.015);
  // 0.27 % of a normal law lies beyond 3 sigma: 540 of 200 000, give or take 23.
  CHECK(beyond_three > 440);
  CHECK(beyond_three < 640);

  GaussianNoise again(42);
  GaussianNoise other(43);
  GaussianNoise first(42);
  const double a = first.next();
  CHECK(again.next() == a);
  CHECK(other.next() != a);
}
