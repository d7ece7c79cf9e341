#pragma once
// The gripper in the simulator. Objects are not bodies: as in the paper, an object is simulated by the gripper's
// state. Closing for a small (big) object means one is there, so the jaws stop at the small (big) object's width
// and hold it; opening lets it go.

#include "firmware/control/teaching.hpp"
#include "firmware/io/command.hpp"
#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"
#include "hal/clock.hpp"
#include "hal/gripper.hpp"

namespace leash::sim {

struct SimGripperParameters {
  /// Open 0.10 m, big object 0.06 m, small object 0.03 m: the controller's own widths, so its width classes
  /// (classify_gripper_width) recognise what the simulated jaws hold.
  GripperParameters widths;
  float speed_mps = 0.10F;  ///< jaw travel speed, opening and closing
};

class SimGripper final : public hal::Gripper {
 public:
  /// The clock must outlive the gripper. It starts open, holding nothing.
  explicit SimGripper(const hal::Clock& clock, const SimGripperParameters& parameters = {});

  /// The action decides where the jaws stop (the simulated object's width), not command.width_m: the world, not
  /// the controller, knows how big the object is. hold_current changes nothing.
  void command(const GripperCommand& command) noexcept override;
  Sample<GripperState> read() noexcept override;

  /// Moves the jaws on by dt_s; the lockstep runner calls it with every physics step.
  void step(float dt_s) noexcept;

  /// Ground truth: the opening of the jaws now.
  float width_m() const noexcept { return width_m_; }

 private:
  const hal::Clock& clock_;
  SimGripperParameters parameters_;
  float width_m_;
  float target_m_;
  bool closing_on_object_ = false;  ///< the target is an object's width, not the open stop
};

}  // namespace leash::sim
