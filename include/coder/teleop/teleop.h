#pragma once

#include "coder/core/action.h"
#include "coder/teleop/joystick_state.h"
#include "coder/teleop/teleop_mapping.h"

namespace coder {
namespace teleop {

/// What the operator asks for at one update.
struct TeleopOutput {
  bool deadman = false;  ///< the deadman button is held
  bool send = false;  ///< step the arm with `action` now (held, or the one zero action at release)
  core::Action action;  ///< valid: every value clamped to [-1, 1]
  bool start = false;   ///< rising edges of the episode buttons
  bool end = false;
  bool success = false;
  bool reset = false;
};

/// Turns joystick state into arm actions the way teleop_twist_joy does:
/// nothing moves unless the deadman is held; releasing it sends exactly one
/// zero action; buttons act once per press. The gripper command persists
/// between presses of its close and open buttons.
class Teleop {
 public:
  explicit Teleop(TeleopMapping mapping);
  TeleopOutput update(const JoystickState& state);
  float gripper() const { return gripper_; }

 private:
  bool edge(const JoystickState& state, int button, bool* previous);
  TeleopMapping mapping_;
  bool was_deadman_ = false;
  bool start_ = false, end_ = false, success_ = false, reset_ = false;
  float gripper_ = 1.0F;
};

}  // namespace teleop
}  // namespace coder
