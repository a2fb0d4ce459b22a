#include "coder/teleop/joystick_state.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "coder/core/error.h"

namespace coder {
namespace teleop {

JoystickEvent JoystickEvent::decode(const std::uint8_t* bytes) {
  JoystickEvent e;
  std::memcpy(&e.time_ms, bytes, 4);
  std::memcpy(&e.value, bytes + 4, 2);
  e.type = bytes[6];
  e.number = bytes[7];
  return e;
}

void JoystickEvent::encode(std::uint8_t* bytes) const {
  std::memcpy(bytes, &time_ms, 4);
  std::memcpy(bytes + 4, &value, 2);
  bytes[6] = type;
  bytes[7] = number;
}

JoystickState::JoystickState(double deadzone) : deadzone_(deadzone) {
  if (!(deadzone >= 0.0 && deadzone < 1.0)) {
    throw InvalidInput("joystick deadzone " + std::to_string(deadzone) + " is outside [0, 1)");
  }
}

void JoystickState::apply(const JoystickEvent& event) {
  const auto kind = static_cast<std::uint8_t>(event.type & ~JoystickEvent::kInit);
  if (kind == JoystickEvent::kAxis) {
    if (event.number >= axes_.size()) {
      axes_.resize(event.number + 1U, 0);
    }
    axes_[event.number] = event.value;
  } else if (kind == JoystickEvent::kButton) {
    if (event.number >= buttons_.size()) {
      buttons_.resize(event.number + 1U, false);
    }
    buttons_[event.number] = event.value != 0;
  }
}

double JoystickState::axis(std::size_t number) const {
  if (number >= axes_.size()) {
    return 0.0;
  }
  const double raw = std::max(-1.0, axes_[number] / 32767.0);
  const double magnitude = std::abs(raw);
  if (magnitude <= deadzone_) {
    return 0.0;
  }
  return std::copysign((magnitude - deadzone_) / (1.0 - deadzone_), raw);
}

bool JoystickState::button(std::size_t number) const {
  return number < buttons_.size() && buttons_[number];
}

}  // namespace teleop
}  // namespace coder
