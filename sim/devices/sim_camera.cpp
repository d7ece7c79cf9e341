#include "sim/devices/sim_camera.hpp"

#include <cmath>
#include <utility>

namespace leash::sim {

SimCamera::SimCamera(const BulletScene& scene, const hal::Clock& clock, MountReader mount,
                     const SimCameraParameters& parameters)
    : clock_(clock),
      mount_(std::move(mount)),
      parameters_(parameters),
      renderer_(scene, parameters.optics),
      noise_seeds_(parameters.noise_seed) {}

void SimCamera::step() {
  const double now_s = clock_.now_s();
  const double rate_hz = parameters_.frame_rate_hz;
  if (now_s < static_cast<double>(next_exposure_index_) / rate_hz) return;
  // The next exposure is the first one due after now: those missed between two steps are not made up for.
  next_exposure_index_ = static_cast<std::int64_t>(std::floor(now_s * rate_hz)) + 1;

  const CameraMount mount = mount_();
  if (mount.pan.moving) {
    ++counters_.skipped_pan_moving;
    return;
  }
  GrayImage& image = on_loan_ == &images_[0] ? images_[1] : images_[0];
  const CameraPose pose{mount.robot.x_m, mount.robot.y_m, parameters_.mount_height_m,
                        mount.robot.heading_rad + mount.pan.angle_rad};
  renderer_.render(pose, image, noise_seeds_.next());
  latch_.expose(image, mount.pan.angle_rad, now_s);
  ++counters_.exposed;
}

Sample<CameraFrame> SimCamera::read() noexcept {
  const Sample<CameraFrame> frame = latch_.take();
  // A delivered image stays on loan until the next read(), which ends the loan whatever it returns.
  on_loan_ = frame.value.image;
  return frame;
}

}  // namespace leash::sim
