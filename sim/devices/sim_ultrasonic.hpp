#pragma once
// The ultrasonic range finder on the physics body: a cone of rays from the front of the body against the scene's
// walls and blocks (rays skip the robot itself); the nearest echo is the range, as the first echo is for a real
// sensor whose beam spreads.

#include "firmware/io/sample.hpp"
#include "hal/clock.hpp"
#include "hal/ultrasonic.hpp"
#include "sim/physics/bullet_scene.hpp"
#include "sim/physics/robot_body.hpp"

namespace leash::sim {

struct SimUltrasonicParameters {
  int ray_count = 7;                    ///< spread evenly over the cone, edges included; 1: the axis only
  float half_angle_rad = 0.26179939F;   ///< 15 degrees either side of the forward axis
  float height_m = 0.10F;               ///< above the floor, on the body's front surface
  float max_range_m = 4.0F;             ///< nothing nearer: reads this, ok (hal/ultrasonic.hpp)
  float min_range_m = 0.02F;            ///< anything nearer is too close to measure: out_of_range
};

class SimUltrasonic final : public hal::Ultrasonic {
 public:
  /// Scene, body and clock must outlive the sensor.
  SimUltrasonic(const BulletScene& scene, const RobotBody& body, const hal::Clock& clock,
                const SimUltrasonicParameters& parameters = {});

  /// Casts the cone now. Out of range keeps the last ok value and its stamp (hal/ultrasonic.hpp).
  Sample<float> read() noexcept override;

 private:
  /// The nearest echo along the cone, from the sensor; above max_range_m when nothing echoes within it.
  float nearest_echo_m() const;

  const BulletScene& scene_;
  const RobotBody& body_;
  const hal::Clock& clock_;
  SimUltrasonicParameters parameters_;
  Sample<float> last_;
};

}  // namespace leash::sim
