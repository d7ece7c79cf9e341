#pragma once
// The compass on the physics body: the true heading plus Gaussian noise, plus a fixed bias inside an optional
// magnetic anomaly (a steel beam, a motor: a local disturbance the controller has to live with).

#include <cstdint>
#include <optional>

#include "firmware/io/sample.hpp"
#include "hal/clock.hpp"
#include "hal/compass.hpp"
#include "sim/world/gaussian_noise.hpp"
#include "sim/physics/robot_body.hpp"

namespace leash::sim {

/// A disk on the floor inside which the compass reads bias_rad too far counter-clockwise.
struct MagneticAnomaly {
  float centre_x_m = 0.0F;
  float centre_y_m = 0.0F;
  float radius_m = 0.0F;
  float bias_rad = 0.0F;
};

struct SimCompassParameters {
  float noise_sigma_rad = 0.017453292F;   ///< standard deviation of the noise on each read: 1 degree
  std::optional<MagneticAnomaly> anomaly;  ///< none by default
};

class SimCompass final : public hal::Compass {
 public:
  /// Body and clock must outlive the compass. The noise comes from `seed` alone.
  SimCompass(const RobotBody& body, const hal::Clock& clock, std::uint64_t seed,
             const SimCompassParameters& parameters = {});

  /// A new noise draw on every read, in [0, 2 pi).
  Sample<float> read() noexcept override;

 private:
  const RobotBody& body_;
  const hal::Clock& clock_;
  SimCompassParameters parameters_;
  GaussianNoise noise_;
};

}  // namespace leash::sim
