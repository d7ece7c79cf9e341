// Picture textures: generated art is deterministic and contrasted, sampling is oriented as documented, PGM files
// read back exactly and bad ones are refused.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <set>

#include "sim/world/textures.hpp"
#include "tests/unit/memory/temporary_directory.hpp"
#include "tests/unit/world/world_test_support.hpp"

using namespace leash::sim;
using Catch::Matchers::Contains;
using leash::test::write_file;

namespace {

/// FNV-1a over the pixels: pins the generator's output, so a change to it (or a platform that computes it
/// differently) is seen.
std::uint64_t checksum(const GrayTexture& texture) {
  std::uint64_t hash = 0xCBF29CE484222325ULL;
  for (const std::uint8_t pixel : texture.pixels) hash = (hash ^ pixel) * 0x100000001B3ULL;
  return hash;
}

double standard_deviation(const GrayTexture& texture) {
  double sum = 0.0;
  double sum_of_squares = 0.0;
  for (const std::uint8_t pixel : texture.pixels) {
    sum += pixel;
    sum_of_squares += static_cast<double>(pixel) * pixel;
  }
  const double count = static_cast<double>(texture.pixels.size());
  const double mean = sum / count;
  return std::sqrt(sum_of_squares / count - mean * mean);
}

/// Share of pixels whose right or lower neighbour differs by at least 64 levels: where the edges are.
double edge_share(const GrayTexture& texture) {
  int edges = 0;
  for (int y = 0; y + 1 < texture.height_px; ++y) {
    for (int x = 0; x + 1 < texture.width_px; ++x) {
      const int here = texture.at(x, y);
      if (std::abs(here - texture.at(x + 1, y)) >= 64 || std::abs(here - texture.at(x, y + 1)) >= 64) ++edges;
    }
  }
  return static_cast<double>(edges) / static_cast<double>((texture.width_px - 1) * (texture.height_px - 1));
}

std::string pgm_bytes(const GrayTexture& texture, const std::string& header) {
  return header + std::string(texture.pixels.begin(), texture.pixels.end());
}

}  // namespace

TEST_CASE("a generated picture is the same for the same seed, on every platform") {
  const GrayTexture first = generate_picture(42, 100, 80);
  const GrayTexture second = generate_picture(42, 100, 80);
  REQUIRE(first.width_px == 100);
  REQUIRE(first.height_px == 80);
  REQUIRE(first.pixels.size() == 8000);
  CHECK(first.pixels == second.pixels);
  CHECK(checksum(first) == 0x107ED83EEC6D1DA4ULL);
}

TEST_CASE("generated pictures differ across seeds") {
  std::set<std::uint64_t> checksums;
  for (std::uint64_t seed = 0; seed < 50; ++seed) checksums.insert(checksum(generate_picture(seed, 100, 80)));
  CHECK(checksums.size() == 50);
}

TEST_CASE("generated pictures have strong contrast and edges, not noise") {
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const GrayTexture picture = generate_picture(seed, 120, 70);
    INFO("seed " << seed);
    CHECK(standard_deviation(picture) > 40.0);
    CHECK(edge_share(picture) > 0.01);
    CHECK(edge_share(picture) < 0.4);
  }
}

TEST_CASE("tiny pictures are generated without going out of bounds") {
  for (const auto& [width, height] : {std::pair{1, 1}, std::pair{2, 1}, std::pair{1, 9}, std::pair{7, 3}}) {
    const GrayTexture picture = generate_picture(5, width, height);
    CHECK(picture.pixels.size() == static_cast<std::size_t>(width * height));
  }
}

TEST_CASE("a picture's texture has 100 px per metre") {
  WallPicture picture;
  picture.width_m = 1.2F;
  picture.height_m = 0.75F;
  picture.seed = 9;
  const GrayTexture texture = picture_texture(picture);
  CHECK(texture.width_px == 120);
  CHECK(texture.height_px == 75);
  CHECK(texture.pixels == generate_picture(9, 120, 75).pixels);
}

TEST_CASE("sampling runs u from the left edge and v from the bottom edge, bilinearly") {
  // Top row 0, 100; bottom row 200, 250.
  const GrayTexture texture{2, 2, {0, 100, 200, 250}};
  CHECK(texture.sample(0.0F, 1.0F) == 0);
  CHECK(texture.sample(1.0F, 1.0F) == 100);
  CHECK(texture.sample(0.0F, 0.0F) == 200);
  CHECK(texture.sample(1.0F, 0.0F) == 250);
  CHECK(texture.sample(0.25F, 1.0F) == 0);   // the centre of the top-left texel
  CHECK(texture.sample(0.5F, 1.0F) == 50);   // halfway between the top texels
  CHECK(texture.sample(0.5F, 0.5F) == 138);  // the mean of all four, 137.5, rounded
  CHECK(texture.sample(-3.0F, 7.0F) == 0);   // clamped to the top-left corner
  CHECK(texture.sample(std::numeric_limits<float>::quiet_NaN(), 0.0F) == 200);
}

TEST_CASE("a binary PGM reads back exactly, comments included") {
  const leash::test::TemporaryDirectory folder;
  const GrayTexture written = generate_picture(7, 30, 20);
  write_file(folder / "poster.pgm", pgm_bytes(written, "P5\n# made by a test\n30 20\n255\n"));
  const GrayTexture read = load_pgm((folder / "poster.pgm").string());
  CHECK(read.width_px == 30);
  CHECK(read.height_px == 20);
  CHECK(read.pixels == written.pixels);
}

TEST_CASE("a bad PGM is refused with a message naming the problem") {
  const leash::test::TemporaryDirectory folder;
  const GrayTexture picture = generate_picture(7, 30, 20);
  const std::string whole = pgm_bytes(picture, "P5 30 20 255\n");
  write_file(folder / "truncated.pgm", whole.substr(0, whole.size() - 5));
  write_file(folder / "ascii.pgm", "P2\n2 1\n255\n16 240\n");
  write_file(folder / "deep.pgm", "P5 1 1 65535\n\x01\x02");
  write_file(folder / "text.pgm", "hello");
  const auto path = [&folder](const char* name) { return (folder / name).string(); };
  CHECK_THROWS_WITH(load_pgm(path("truncated.pgm")), Contains("truncated PGM: 595 of 600 pixel bytes"));
  CHECK_THROWS_WITH(load_pgm(path("ascii.pgm")), Contains("PGM magic P2: only binary PGM (P5) is read"));
  CHECK_THROWS_WITH(load_pgm(path("deep.pgm")), Contains("only 8-bit PGM (maxval 255)"));
  CHECK_THROWS_WITH(load_pgm(path("text.pgm")), Contains("not a PGM file"));
  CHECK_THROWS_WITH(load_pgm(path("absent.pgm")), Contains("absent.pgm: cannot read"));
}
