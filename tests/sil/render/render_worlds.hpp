#pragma once
// Worlds and helpers for the renderer's tests and benchmark, built in code so every expected value can be read
// off here: rooms are 6 m x 6 m, walls 1.5 m high, bare wall 150, floor 90, ceiling 200.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "sim/render/camera_renderer.hpp"
#include "sim/world/world_description.hpp"

namespace leash::test {

inline constexpr std::uint8_t kPosterGray = 20;  ///< the flat posters: far from the bare wall's 150

inline sim::WorldDescription empty_room() { return sim::WorldDescription{}; }

/// A binary PGM of the poster gray, in the temporary folder for as long as the object lives: long enough for a
/// renderer to load it. Named after the process, since ctest runs test cases in parallel processes.
class PosterFile {
 public:
  PosterFile() : path_(std::filesystem::temp_directory_path() /
                       ("leash_render_poster_" + std::to_string(::getpid()) + ".pgm")) {
    constexpr int kSide_px = 16;
    std::ofstream file(path_, std::ios::binary);
    file << "P5\n" << kSide_px << ' ' << kSide_px << "\n255\n";
    const std::string pixels(kSide_px * kSide_px, static_cast<char>(kPosterGray));
    file.write(pixels.data(), static_cast<std::streamsize>(pixels.size()));
  }
  ~PosterFile() { std::filesystem::remove(path_); }
  PosterFile(const PosterFile&) = delete;
  PosterFile& operator=(const PosterFile&) = delete;

  std::string path() const { return path_.string(); }

  /// A plain dark poster: its edges and corners are the only strong features around it.
  sim::WallPicture on(sim::Wall wall, float along_m, float width_m, float bottom_m, float height_m) const {
    sim::WallPicture poster;
    poster.wall = wall;
    poster.along_m = along_m;
    poster.width_m = width_m;
    poster.bottom_m = bottom_m;
    poster.height_m = height_m;
    poster.image_file = path();
    return poster;
  }

 private:
  std::filesystem::path path_;
};

inline sim::WallPicture generated_picture(sim::Wall wall, float along_m, float width_m, float bottom_m,
                                          float height_m, std::uint64_t seed) {
  sim::WallPicture picture;
  picture.wall = wall;
  picture.along_m = along_m;
  picture.width_m = width_m;
  picture.bottom_m = bottom_m;
  picture.height_m = height_m;
  picture.seed = seed;
  return picture;
}

/// The default world's layout (sim/worlds/fig4.yaml), with the second north picture replaced by a flat poster
/// at along 1.8 .. 2.6 m (x, on the north wall), 0.5 .. 1.0 m above the floor: corners with known positions.
inline sim::WorldDescription fig4_like_room(const PosterFile& poster) {
  using sim::Wall;
  sim::WorldDescription world;
  world.pictures = {
      generated_picture(Wall::north, 0.3F, 1.0F, 0.40F, 0.80F, 101),
      poster.on(Wall::north, 1.8F, 0.8F, 0.50F, 0.50F),
      generated_picture(Wall::north, 3.2F, 1.2F, 0.30F, 0.70F, 103),
      generated_picture(Wall::north, 4.9F, 0.8F, 0.45F, 0.85F, 104),
      generated_picture(Wall::east, 0.5F, 1.3F, 0.35F, 0.90F, 201),
      generated_picture(Wall::east, 2.4F, 0.9F, 0.50F, 0.70F, 202),
      generated_picture(Wall::east, 4.0F, 1.1F, 0.30F, 1.00F, 203),
      generated_picture(Wall::south, 0.2F, 0.9F, 0.40F, 0.70F, 301),
      generated_picture(Wall::south, 1.6F, 1.1F, 0.30F, 0.90F, 302),
      generated_picture(Wall::south, 3.3F, 0.7F, 0.55F, 0.75F, 303),
      generated_picture(Wall::south, 4.6F, 1.0F, 0.35F, 0.80F, 304),
      generated_picture(Wall::west, 0.4F, 1.0F, 0.45F, 0.80F, 401),
      generated_picture(Wall::west, 2.2F, 1.2F, 0.30F, 0.90F, 402),
      generated_picture(Wall::west, 4.3F, 0.9F, 0.40F, 1.00F, 403),
  };
  world.blocks = {
      {"P", {255, 255, 255}, 3.0F, 5.0F, 0.3F, 0.3F, 0.25F, 0.0F},
      {"A", {220, 40, 40}, 1.0F, 2.5F, 0.3F, 0.3F, 0.25F, 0.0F},
      {"B", {40, 70, 220}, 4.8F, 1.0F, 0.3F, 0.3F, 0.25F, 0.0F},
  };
  world.start = {3.0F, 3.0F, 1.5707964F};
  return world;
}

inline sim::CameraRendererParameters noiseless() {
  sim::CameraRendererParameters parameters;
  parameters.noise_sigma_gray = 0.0F;
  return parameters;
}

}  // namespace leash::test
