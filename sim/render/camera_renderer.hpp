#pragma once
// The simulated camera's optics: the gray image (firmware/io/gray_image.hpp) that the Bullet scene shows from a
// camera pose. A 2.5D renderer: every surface of the scene is vertical (walls, block faces), so one horizontal
// ray per image column finds everything that column can see, and each row only picks a height on it.
//
// Geometry, the exact inverse of the firmware's pixel azimuth (firmware/vision/azimuth.hpp):
//   column x_px looks along  yaw - atan((x_px - cx_px) / f_px),       cx_px = (W - 1) / 2
//   row y_px sees height     z = camera height + depth * (cy_px - y_px) / f_px,   cy_px = (H - 1) / 2
// with f_px = GrayImage::focal_length_px() for both axes (square pixels), row 0 at the top, and depth the
// distance along the optical axis (a pinhole camera's depth: straight edges stay straight in the image).
// Bullet's rayTest (BulletScene::cast_all) tells which surfaces a column's ray crosses; where exactly, and
// through which face of a block, comes from the world's geometry, because Bullet's convex ray cast is approximate.
// What a pixel shows: the nearest surface that reaches its height z; a wall gives its picture's texture where
// a picture hangs, else the bare wall gray; a block gives its colour's luma shaded by the face's normal, and
// its top face where the pixel's ray comes down onto it; nothing: the floor below the camera, the ceiling above.

#include <array>
#include <cstdint>
#include <vector>

#include "firmware/io/gray_image.hpp"
#include "sim/physics/bullet_scene.hpp"
#include "sim/render/pixel_noise.hpp"
#include "sim/render/mipmapped_texture.hpp"
#include "sim/world/textures.hpp"
#include "sim/world/world_description.hpp"

namespace leash::sim {

/// Height of the camera's optical centre above the floor on the robot.
inline constexpr float kCameraMountHeight_m = 0.30F;

/// Where the camera is and where it looks, in the world frame (x east, y north, z up). Ground truth.
struct CameraPose {
  float x_m = 0.0F;
  float y_m = 0.0F;
  float height_m = kCameraMountHeight_m;
  float yaw_rad = 0.0F;  ///< optical axis, counter-clockwise from +x: the robot's heading plus the pan angle
};

struct CameraRendererParameters {
  /// Longest ray. Beyond any room's diagonal; a column that hits nothing shows floor and ceiling.
  float max_range_m = 20.0F;
  /// Standard deviation of the Gaussian noise added to every pixel, in gray levels; 0 renders without noise.
  /// 2 is a clean webcam in good light.
  float noise_sigma_gray = 2.0F;
  /// Block faces are lit by one distant light: gray = luma * (ambient + diffuse * normal . light), so faces of
  /// different orientation differ, as under a room's real lighting.
  /// 30 degrees: not a multiple of 45, so the four faces of an unrotated block all get different grays.
  float light_azimuth_rad = 0.5235988F;
  /// 45 degrees above the horizon: the top face (seen from above a low block) is lit, side faces moderately.
  float light_elevation_rad = 0.7853982F;
  float ambient_shading = 0.7F;  ///< shading factor of a face lit edge-on (normal . light = 0)
  float diffuse_shading = 0.3F;  ///< added for a face lit head-on, subtracted for one facing away
};

class CameraRenderer {
 public:
  /// Prepares the texture of every picture of the scene's world (generated from its seed or loaded from its
  /// PGM file; throws std::runtime_error like load_pgm). `scene` must outlive the renderer.
  explicit CameraRenderer(const BulletScene& scene, const CameraRendererParameters& parameters = {});
  CameraRenderer(const CameraRenderer&) = delete;  // the placed pictures point into its own textures
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  const CameraRendererParameters& parameters() const { return parameters_; }

  /// Writes every pixel of `image` with what the camera sees from `pose`. The noise is drawn from `noise_seed`
  /// alone, so the same pose and seed give the same image, bit for bit. The renderer allocates nothing here
  /// (Bullet's all-hits ray callback, inside BulletScene::cast_all, still fills small arrays of its own per ray).
  void render(const CameraPose& pose, GrayImage& image, std::uint64_t noise_seed);

 private:
  /// A picture in its wall's coordinates, ready for the per-pixel test.
  struct PlacedPicture {
    float left_m = 0.0F;  ///< along the wall
    float right_m = 0.0F;
    float bottom_m = 0.0F;
    float top_m = 0.0F;
    const MipmappedTexture* texture = nullptr;
    float texels_per_m = 0.0F;  ///< along the wall, at the texture's finest level
  };

  /// What the renderer needs of a block: its footprint (where a ray enters it, through which face, and where it
  /// leaves it) and its colour's luma.
  struct BlockLook {
    float centre_x_m = 0.0F;
    float centre_y_m = 0.0F;
    float cos_yaw = 1.0F;
    float sin_yaw = 0.0F;
    float half_size_x_m = 0.0F;
    float half_size_y_m = 0.0F;
    float height_m = 0.0F;
    float luma = 0.0F;
    float top_gray = 0.0F;
  };

  /// One surface crossed by the current column's ray, nearest first; reused from column to column.
  struct ColumnSurface {
    float depth_m = 0.0F;       ///< where the ray meets it, along the optical axis
    float exit_depth_m = 0.0F;  ///< where the ray leaves the solid behind it; blocks only, else = depth_m
    float top_m = 0.0F;         ///< the surface reaches from the floor up to here
    float gray = 0.0F;          ///< a block's shaded face, a wall's bare gray
    float top_gray = 0.0F;      ///< a block's top face
    float along_m = 0.0F;       ///< walls: where the ray meets it, along the wall
    float metres_per_pixel = 0.0F;  ///< walls: the width of wall one pixel sees there (for texture filtering)
    const std::vector<PlacedPicture>* pictures = nullptr;  ///< walls: the pictures on that wall; blocks: nullptr
  };

  /// Where a horizontal ray crosses a block's footprint: distances along the ray's unit direction, and the
  /// outward normal of the face it enters through. entry_m > exit_m when it misses.
  struct FootprintCrossing {
    float entry_m = 0.0F;
    float exit_m = 0.0F;
    float normal_x = 0.0F;
    float normal_y = 0.0F;
  };

  float shading(const btVector3& normal) const;
  static FootprintCrossing cross_footprint(const BlockLook& block, float x_m, float y_m, float direction_x,
                                           float direction_y);
  void collect_surfaces(const CameraPose& pose, float direction_x, float direction_y, float depth_per_distance);
  float gray_seen(float camera_height_m, float row_slope) const;
  /// The picture gray at height z_m, or the bare wall where no picture hangs.
  static float wall_gray(const ColumnSurface& wall, float z_m);

  const BulletScene& scene_;
  CameraRendererParameters parameters_;
  PixelNoise noise_;
  btVector3 light_direction_{0, 0, 1};  ///< unit vector toward the light
  float ray_height_m_ = 0.0F;  ///< where the column rays run: low enough to cross every wall and block
  std::vector<MipmappedTexture> textures_;                    ///< one per WorldDescription::pictures, same order
  std::array<std::vector<PlacedPicture>, 4> pictures_;   ///< indexed by Wall
  std::vector<BlockLook> blocks_;                        ///< one per WorldDescription::blocks, same order
  std::array<float, GrayImage::kWidth_px> column_cos_{}; ///< cos and sin of each column's angle off the axis
  std::array<float, GrayImage::kWidth_px> column_sin_{};
  std::array<float, GrayImage::kHeight_px> row_slope_{}; ///< (cy - y) / f: height gained per metre of depth
  std::vector<RayHit> hits_;
  std::vector<ColumnSurface> surfaces_;
};

}  // namespace leash::sim
