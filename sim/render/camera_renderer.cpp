#include "sim/render/camera_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/render/wall_coordinates.hpp"

namespace leash::sim {
namespace {

constexpr float kCentreX_px = static_cast<float>(GrayImage::kWidth_px - 1) / 2.0F;
constexpr float kCentreY_px = static_cast<float>(GrayImage::kHeight_px - 1) / 2.0F;

/// Rec. 601 luma: the gray a monochrome camera of typical spectral response records for an RGB surface.
float luma(const RgbColour& colour) {
  return 0.299F * static_cast<float>(colour.red) + 0.587F * static_cast<float>(colour.green) +
         0.114F * static_cast<float>(colour.blue);
}

std::uint8_t to_gray_level(float value) {
  return static_cast<std::uint8_t>(std::clamp(value, 0.0F, 255.0F) + 0.5F);
}

/// Below this cosine between a column's ray and a wall's normal the footprint stops growing: grazing views.
constexpr float kMinIncidence = 0.2F;

}  // namespace

CameraRenderer::CameraRenderer(const BulletScene& scene, const CameraRendererParameters& parameters)
    : scene_(scene), parameters_(parameters), noise_(parameters.noise_sigma_gray) {
  const WorldDescription& world = scene.world();
  const float light_horizontal = std::cos(parameters.light_elevation_rad);
  light_direction_ = btVector3(light_horizontal * std::cos(parameters.light_azimuth_rad),
                               light_horizontal * std::sin(parameters.light_azimuth_rad),
                               std::sin(parameters.light_elevation_rad));

  // Every surface stands on the floor, so a ray at half the lowest surface's height crosses all of them, and
  // where it meets one is where any ray of the same column meets it (the faces are vertical).
  float lowest_top_m = world.wall_height_m;
  for (const Block& block : world.blocks) lowest_top_m = std::min(lowest_top_m, block.height_m);
  ray_height_m_ = 0.5F * lowest_top_m;

  // Reserved first: the placed pictures point into this vector.
  textures_.reserve(world.pictures.size());
  for (const WallPicture& picture : world.pictures) {
    textures_.emplace_back(picture_texture(picture));
    const MipmappedTexture& texture = textures_.back();
    pictures_[static_cast<std::size_t>(picture.wall)].push_back(
        {picture.along_m, picture.along_m + picture.width_m, picture.bottom_m, picture.bottom_m + picture.height_m,
         &texture, static_cast<float>(texture.base().width_px) / picture.width_m});
  }

  for (const Block& block : world.blocks) {
    BlockLook look;
    look.centre_x_m = block.x_m;
    look.centre_y_m = block.y_m;
    look.cos_yaw = std::cos(block.yaw_rad);
    look.sin_yaw = std::sin(block.yaw_rad);
    look.half_size_x_m = 0.5F * block.size_x_m;
    look.half_size_y_m = 0.5F * block.size_y_m;
    look.height_m = block.height_m;
    look.luma = luma(block.colour);
    look.top_gray = look.luma * shading(btVector3(0, 0, 1));
    blocks_.push_back(look);
  }

  const float focal_px = GrayImage::focal_length_px();
  for (int x = 0; x < GrayImage::kWidth_px; ++x) {
    const float offset_rad = std::atan((static_cast<float>(x) - kCentreX_px) / focal_px);
    column_cos_[static_cast<std::size_t>(x)] = std::cos(offset_rad);
    column_sin_[static_cast<std::size_t>(x)] = std::sin(offset_rad);
  }
  for (int y = 0; y < GrayImage::kHeight_px; ++y) {
    row_slope_[static_cast<std::size_t>(y)] = (kCentreY_px - static_cast<float>(y)) / focal_px;
  }

  // A ray crosses each object at most once: more than enough room, so render() never allocates.
  const std::size_t surface_count = 4 + world.blocks.size();
  hits_.reserve(surface_count);
  surfaces_.reserve(surface_count);
}

float CameraRenderer::shading(const btVector3& normal) const {
  return parameters_.ambient_shading + parameters_.diffuse_shading * static_cast<float>(normal.dot(light_direction_));
}

CameraRenderer::FootprintCrossing CameraRenderer::cross_footprint(const BlockLook& block, float x_m, float y_m,
                                                                  float direction_x, float direction_y) {
  // Slab test in the block's frame: the ray is inside the footprint once it has entered both slabs and until it
  // leaves either; the slab entered last is the face it came in through.
  const float dx = x_m - block.centre_x_m;
  const float dy = y_m - block.centre_y_m;
  const float origin[2] = {dx * block.cos_yaw + dy * block.sin_yaw, -dx * block.sin_yaw + dy * block.cos_yaw};
  const float direction[2] = {direction_x * block.cos_yaw + direction_y * block.sin_yaw,
                              -direction_x * block.sin_yaw + direction_y * block.cos_yaw};
  const float half_size[2] = {block.half_size_x_m, block.half_size_y_m};
  FootprintCrossing crossing;
  crossing.entry_m = -std::numeric_limits<float>::infinity();
  crossing.exit_m = std::numeric_limits<float>::infinity();
  int entry_axis = 0;
  for (int axis = 0; axis < 2; ++axis) {
    if (direction[axis] == 0.0F) {
      // Parallel to this slab: inside it for ever, or never.
      if (std::abs(origin[axis]) > half_size[axis]) crossing.exit_m = -crossing.exit_m;
      continue;
    }
    const float far_side_m = std::copysign(half_size[axis], direction[axis]);
    const float enter_m = (-far_side_m - origin[axis]) / direction[axis];
    if (enter_m > crossing.entry_m) {
      crossing.entry_m = enter_m;
      entry_axis = axis;
    }
    crossing.exit_m = std::min(crossing.exit_m, (far_side_m - origin[axis]) / direction[axis]);
  }
  // The entry face's outward normal points against the ray along the entry axis; back to the world frame.
  const float local_normal[2] = {entry_axis == 0 ? -std::copysign(1.0F, direction[0]) : 0.0F,
                                 entry_axis == 1 ? -std::copysign(1.0F, direction[1]) : 0.0F};
  crossing.normal_x = local_normal[0] * block.cos_yaw - local_normal[1] * block.sin_yaw;
  crossing.normal_y = local_normal[0] * block.sin_yaw + local_normal[1] * block.cos_yaw;
  return crossing;
}

void CameraRenderer::collect_surfaces(const CameraPose& pose, float direction_x, float direction_y,
                                      float depth_per_distance) {
  const WorldDescription& world = scene_.world();
  const btVector3 from(pose.x_m, pose.y_m, ray_height_m_);
  const btVector3 to = from + parameters_.max_range_m * btVector3(direction_x, direction_y, 0);
  scene_.cast_all(from, to, hits_);
  // Bullet says which surfaces the ray crosses; where exactly comes from the world's geometry, because Bullet's
  // convex ray cast is approximate (measured: walls off by up to 12 mm, and block normals rounded over about
  // 1.5 degrees around each vertical edge, which would blur every block corner over several columns).
  surfaces_.clear();
  for (const RayHit& hit : hits_) {
    ColumnSurface surface;
    const auto index = static_cast<std::size_t>(hit.surface.index);
    float distance_m = 0.0F;
    float exit_m = 0.0F;
    if (hit.surface.kind == SurfaceKind::wall) {
      const auto wall = static_cast<Wall>(hit.surface.index);
      distance_m = distance_to_wall_m(world, wall, pose.x_m, pose.y_m, direction_x, direction_y);
      // Bullet also reports the walls' outer sides and the ends that overlap at the corners; only an inner
      // face the ray really crosses counts.
      if (!(distance_m <= parameters_.max_range_m)) continue;
      exit_m = distance_m;
      surface.top_m = world.wall_height_m;
      surface.gray = static_cast<float>(world.wall_gray);
      surface.along_m =
          along_wall_m(world, wall, pose.x_m + distance_m * direction_x, pose.y_m + distance_m * direction_y);
      surface.pictures = &pictures_[index];
      // A pixel spans depth / f of wall facing it, more where the wall is seen at a slant.
      const bool faces_y = wall == Wall::south || wall == Wall::north;
      const float incidence = std::max(std::fabs(faces_y ? direction_y : direction_x), kMinIncidence);
      surface.metres_per_pixel = distance_m * depth_per_distance / (GrayImage::focal_length_px() * incidence);
    } else {
      const BlockLook& block = blocks_[index];
      const FootprintCrossing crossing = cross_footprint(block, pose.x_m, pose.y_m, direction_x, direction_y);
      // A graze that Bullet's tolerance counts as a hit and the exact geometry does not.
      if (!(crossing.entry_m <= crossing.exit_m) || crossing.exit_m < 0.0F) continue;
      distance_m = std::max(crossing.entry_m, 0.0F);
      exit_m = crossing.exit_m;
      surface.top_m = block.height_m;
      surface.gray = block.luma * shading(btVector3(crossing.normal_x, crossing.normal_y, 0));
      surface.top_gray = block.top_gray;
    }
    surface.depth_m = distance_m * depth_per_distance;
    surface.exit_depth_m = exit_m * depth_per_distance;
    surfaces_.push_back(surface);
  }
  std::sort(surfaces_.begin(), surfaces_.end(),
            [](const ColumnSurface& a, const ColumnSurface& b) { return a.depth_m < b.depth_m; });
  // The walls close the room: nothing behind the nearest one can show.
  const auto nearest_wall = std::find_if(surfaces_.begin(), surfaces_.end(),
                                         [](const ColumnSurface& surface) { return surface.pictures != nullptr; });
  if (nearest_wall != surfaces_.end()) surfaces_.erase(nearest_wall + 1, surfaces_.end());
}

float CameraRenderer::wall_gray(const ColumnSurface& wall, float z_m) {
  for (const PlacedPicture& picture : *wall.pictures) {
    if (wall.along_m >= picture.left_m && wall.along_m < picture.right_m && z_m >= picture.bottom_m &&
        z_m < picture.top_m) {
      const float u = (wall.along_m - picture.left_m) / (picture.right_m - picture.left_m);
      const float v = (z_m - picture.bottom_m) / (picture.top_m - picture.bottom_m);
      return picture.texture->sample(u, v, wall.metres_per_pixel * picture.texels_per_m);
    }
  }
  return wall.gray;
}

float CameraRenderer::gray_seen(float camera_height_m, float row_slope) const {
  const WorldDescription& world = scene_.world();
  for (const ColumnSurface& surface : surfaces_) {
    const float z_m = camera_height_m + surface.depth_m * row_slope;
    // Below the floor at this surface: the pixel's ray reached the floor in front of it.
    if (z_m < 0.0F) return static_cast<float>(world.floor_gray);
    if (z_m <= surface.top_m) return surface.pictures != nullptr ? wall_gray(surface, z_m) : surface.gray;
    // Above the surface where the ray meets it, but at or below its top where the ray leaves it: the ray came
    // down onto the top face. Otherwise it passes over, on to the next surface.
    if (camera_height_m + surface.exit_depth_m * row_slope <= surface.top_m) return surface.top_gray;
  }
  return static_cast<float>(row_slope < 0.0F ? world.floor_gray : world.ceiling_gray);
}

void CameraRenderer::render(const CameraPose& pose, GrayImage& image, std::uint64_t noise_seed) {
  PixelNoise::Stream noise = noise_.stream(noise_seed);
  const bool noisy = parameters_.noise_sigma_gray > 0.0F;
  const float cos_yaw = std::cos(pose.yaw_rad);
  const float sin_yaw = std::sin(pose.yaw_rad);
  for (int x = 0; x < GrayImage::kWidth_px; ++x) {
    const float c = column_cos_[static_cast<std::size_t>(x)];
    const float s = column_sin_[static_cast<std::size_t>(x)];
    // The direction at yaw - offset: columns right of the centre look clockwise of the optical axis.
    collect_surfaces(pose, cos_yaw * c + sin_yaw * s, sin_yaw * c - cos_yaw * s, c);
    for (int y = 0; y < GrayImage::kHeight_px; ++y) {
      float gray = gray_seen(pose.height_m, row_slope_[static_cast<std::size_t>(y)]);
      if (noisy) gray += noise.next();
      image.at(x, y) = to_gray_level(gray);
    }
  }
}

}  // namespace leash::sim
