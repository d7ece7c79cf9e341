#pragma once
// The camera on the pan servo in the simulator (hal::Camera): it exposes at its frame rate on the simulator's
// clock and renders the scene (sim/render/camera_renderer.hpp) from where the robot and the pan servo are at that
// instant. It reads them through a callback, so it depends on no robot or servo class, only on what it needs.
//
// The simulator's one shortcut: an exposure that falls while the pan servo is moving is neither rendered nor
// delivered. A real camera delivers that frame, smeared by the motion, and the controller discards it, as it
// discards every frame taken while the pan moves; skipping it changes nothing the controller does and saves the
// render.

#include <array>
#include <cstdint>
#include <functional>

#include "firmware/io/device_values.hpp"
#include "firmware/io/gray_image.hpp"
#include "firmware/io/sample.hpp"
#include "hal/camera.hpp"
#include "hal/camera_frame_latch.hpp"
#include "hal/clock.hpp"
#include "sim/geometry/pose.hpp"
#include "sim/physics/bullet_scene.hpp"
#include "sim/render/camera_renderer.hpp"
#include "sim/world/splitmix64.hpp"

namespace leash::sim {

/// Where the camera is carried at the instant of an exposure: ground truth, the controller never sees it.
struct CameraMount {
  Pose2D robot;       ///< the pan axis stands on the robot's axis and carries the camera's optical centre
  PanServoState pan;  ///< the angle the servo has really reached, and whether it is still moving
};

struct SimCameraParameters {
  /// Exposures per second of sim time, due at k / frame_rate_hz (k = 0, 1, ...). 15 Hz: a webcam in room light,
  /// several frames per pan stop. Must be > 0.
  double frame_rate_hz = 15.0;
  float mount_height_m = kCameraMountHeight_m;  ///< the optical centre above the floor
  std::uint64_t noise_seed = 1;                 ///< every frame's noise follows from it: same seed, same frames
  CameraRendererParameters optics;
};

class SimCamera final : public hal::Camera {
 public:
  using MountReader = std::function<CameraMount()>;

  /// Scene and clock must outlive the camera. Prepares the renderer (the wall pictures' textures: throws
  /// std::runtime_error when a picture's image file cannot be read).
  SimCamera(const BulletScene& scene, const hal::Clock& clock, MountReader mount,
            const SimCameraParameters& parameters = {});

  /// The lockstep runner calls this after every physics step, once the clock, the body and the pan servo have
  /// moved on (at least once per frame period, or exposures are lost). When an exposure is due at or before the
  /// clock's now, one frame is taken: from the mount as read now and stamped now, so the image, its stamp and its
  /// pan angle agree. Exposures that fell due between two calls collapse into that one frame (a real camera's
  /// extra frames would only have been superseded before the controller's next read). While the pan moves, the
  /// due exposure is skipped (see above).
  void step();

  Sample<CameraFrame> read() noexcept override;

  struct Counters {
    std::uint32_t exposed = 0;              ///< frames rendered and handed to the latch
    std::uint32_t skipped_pan_moving = 0;   ///< exposures that fell while the pan servo moved
  };
  const Counters& counters() const { return counters_; }

 private:
  const hal::Clock& clock_;
  MountReader mount_;
  SimCameraParameters parameters_;
  CameraRenderer renderer_;
  SplitMix64 noise_seeds_;
  std::int64_t next_exposure_index_ = 0;  ///< the next exposure is due at this index / frame_rate_hz
  /// Two images, because the frame on loan to the controller (delivered by the last read()) must stay unchanged
  /// until the next read(); a new exposure renders into the other one.
  std::array<GrayImage, 2> images_{};
  const GrayImage* on_loan_ = nullptr;
  hal::CameraFrameLatch latch_;
  Counters counters_;
};

}  // namespace leash::sim
