#pragma once
// The controller: one step() per control period, a sensor snapshot in, actuator commands out.
//
//   safety check -> gripper buttons -> heading estimate -> pan sweep + vision (a panorama about once per sweep)
//   -> navigator (place cells, couples, action evaluation, teaching) -> wheel speeds
//
// Construct it once (it holds about 4 MB with DefaultCapacity: allocate it at start-up, not on a stack);
// after that step() allocates nothing and reads nothing but its argument.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "firmware/common/capacity.hpp"
#include "firmware/control/drive_kinematics.hpp"
#include "firmware/control/heading_estimator.hpp"
#include "firmware/control/navigator.hpp"
#include "firmware/control/pan_sweep.hpp"
#include "firmware/control/safety_monitor.hpp"
#include "firmware/control/teaching.hpp"
#include "firmware/io/command.hpp"
#include "firmware/io/snapshot.hpp"
#include "firmware/vision/landmark_extractor.hpp"
#include "firmware/vision/panorama.hpp"

namespace leash {

struct ControllerParameters {
  NavigatorParameters navigator;
  VisionParameters vision;
  PanSweepParameters pan_sweep;
  SafetyParameters safety;
  TeachingParameters teaching;
  GripperParameters gripper;
  DriveGeometry drive;
  HeadingEstimatorParameters heading_estimator;
};

template <class Capacity = DefaultCapacity>
class Controller {
 public:
  explicit Controller(const ControllerParameters& parameters = {})
      : parameters_(parameters),
        navigator_(parameters.navigator),
        extractor_(parameters.vision),
        sweep_(parameters.pan_sweep),
        safety_(parameters.safety),
        heading_estimator_(parameters.heading_estimator) {}

  ControllerCommand step(const SensorSnapshot& snapshot) {
    ControllerCommand command;
    command.gripper = buttons_.update(snapshot.joystick.ok() ? snapshot.joystick.value : JoystickState{},
                                      parameters_.teaching, parameters_.gripper);
    command.pan_servo = sweep_.command();

    const SafetyVerdict verdict = safety_.check(snapshot);
    if (verdict.stop != SafetyStop::none) {
      command.safety_stop = verdict.stop;
      command.safety_stop_status = static_cast<std::uint8_t>(verdict.status);
      navigator_.reset_short_term();
      return command;
    }

    const float heading_rad = heading_estimator_.update(snapshot.time_s, snapshot.compass_heading_rad.value,
                                                        snapshot.wheels.value, parameters_.drive);
    sweep_.align(heading_rad);
    const Panorama<Capacity>* panorama = take_camera_frame(snapshot, heading_rad);
    command.pan_servo = sweep_.command();

    if (snapshot.gripper.ok() && std::isfinite(snapshot.gripper.value.width_m)) {
      gripper_class_.update(snapshot.time_s, snapshot.gripper.value.width_m, parameters_.gripper);
    }
    const bool joystick_usable = snapshot.joystick.ok() && snapshot.joystick.value.connected;
    NavigatorInput input;
    input.time_s = snapshot.time_s;
    input.heading_rad = heading_rad;
    command.blocked_ahead = verdict.blocked_ahead;
    input.range_m = verdict.blocked_ahead ? 0.0F : snapshot.ultrasonic_range_m.value;
    input.gripper = gripper_class_.value();
    input.teacher = joystick_usable
                        ? teacher_turn(snapshot.joystick.value.axes[JoystickState::kTurnAxis], parameters_.teaching)
                        : TeacherTurn{};
    command.wheels = wheel_command(navigator_.step(input, panorama, &panorama_builder_.slots()), parameters_.drive);
    return command;
  }

  const Navigator<Capacity>& navigator() const { return navigator_; }
  Navigator<Capacity>& mutable_navigator() { return navigator_; }
  const ControllerParameters& parameters() const { return parameters_; }

 private:
  /// Runs the vision on the frame the sweep waits for, and the place cells' recognition of the landmarks it kept,
  /// so that a panorama's cost is spread over its images; returns the panorama when that frame completed one. The
  /// panorama stays in the builder until the next frame starts a new one, so nothing is copied.
  const Panorama<Capacity>* take_camera_frame(const SensorSnapshot& snapshot, float heading_rad) {
    const CameraFrame& frame = snapshot.camera.value;
    if (!snapshot.camera.ok() || frame.image == nullptr || !sweep_.wants(frame, snapshot.pan_servo.value)) {
      return nullptr;
    }
    if (panorama_complete_) panorama_builder_.begin();
    extractor_.extract(*frame.image, heading_rad, frame.pan_angle_rad, image_landmarks_);
    image_views_.clear();
    for (const Landmark& landmark : image_landmarks_) {
      const int slot = panorama_builder_.add(landmark);
      if (slot != kNone) image_views_.put(static_cast<std::size_t>(slot), landmark.view);
    }
    navigator_.recognise_landmarks(image_views_);
    panorama_complete_ = sweep_.advance();
    return panorama_complete_ ? &panorama_builder_.landmarks() : nullptr;
  }

  ControllerParameters parameters_;
  Navigator<Capacity> navigator_;
  LandmarkExtractor extractor_;
  PanSweep sweep_;
  SafetyMonitor safety_;
  HeadingEstimator heading_estimator_;
  GripperButtons buttons_;
  GripperClass gripper_class_;
  BoundedVector<Landmark, kMaxLandmarksPerImage> image_landmarks_;
  SlotViews<kMaxLandmarksPerImage> image_views_;  ///< the landmarks of image_landmarks_ the panorama kept
  PanoramaBuilder<Capacity::landmarks_per_panorama> panorama_builder_;
  bool panorama_complete_ = false;
};

}  // namespace leash
