#include "coder/teleop/teleop.h"

#include <algorithm>

namespace coder {
namespace teleop {

Teleop::Teleop(TeleopMapping mapping) : mapping_(std::move(mapping)) {}

bool Teleop::edge(const JoystickState& state, int button, bool* previous) {
  const bool now = state.button(static_cast<std::size_t>(button));
  const bool rising = now && !*previous;
  *previous = now;
  return rising;
}

TeleopOutput Teleop::update(const JoystickState& state) {
  TeleopOutput out;
  if (state.button(static_cast<std::size_t>(mapping_.gripper_close_button))) {
    gripper_ = -1.0F;
  } else if (state.button(static_cast<std::size_t>(mapping_.gripper_open_button))) {
    gripper_ = 1.0F;
  }
  out.deadman = state.button(static_cast<std::size_t>(mapping_.deadman_button));
  if (out.deadman) {
    float v[3];
    for (int i = 0; i < 3; ++i) {
      const double a = state.axis(static_cast<std::size_t>(mapping_.axes[i])) * mapping_.scales[i];
      v[i] = static_cast<float>(std::clamp(a, -1.0, 1.0));
    }
    out.action = core::Action{v[0], v[1], v[2], gripper_};
    out.send = true;
  } else if (was_deadman_) {
    out.action = core::Action{0.0F, 0.0F, 0.0F, gripper_};  // one zero motion at release
    out.send = true;
  }
  was_deadman_ = out.deadman;
  out.start = edge(state, mapping_.start_button, &start_);
  out.end = edge(state, mapping_.end_button, &end_);
  out.success = edge(state, mapping_.success_button, &success_);
  out.reset = edge(state, mapping_.reset_button, &reset_);
  return out;
}

}  // namespace teleop
}  // namespace coder
