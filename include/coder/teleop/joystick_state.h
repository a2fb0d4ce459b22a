#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace coder {
namespace teleop {

/// One record of the Linux joystick API (struct js_event in linux/joystick.h):
/// u32 time [ms], s16 value, u8 type, u8 number, in the host's byte order.
struct JoystickEvent {
  static constexpr std::size_t kSize = 8;
  static constexpr std::uint8_t kButton = 0x01;
  static constexpr std::uint8_t kAxis = 0x02;
  static constexpr std::uint8_t kInit = 0x80;  ///< synthetic event giving the initial state

  std::uint32_t time_ms = 0;
  std::int16_t value = 0;
  std::uint8_t type = 0;
  std::uint8_t number = 0;

  /// Decodes exactly kSize bytes as read from /dev/input/js*.
  static JoystickEvent decode(const std::uint8_t* bytes);
  /// The inverse, for tests and pseudo-devices.
  void encode(std::uint8_t* bytes) const;
};

/// Current axes and buttons of a joystick, built from its event stream.
class JoystickState {
 public:
  /// @param deadzone fraction of full scale [0, 1) read as zero; the rest is
  ///        rescaled so that the output still reaches +-1.
  explicit JoystickState(double deadzone = 0.05);

  /// Applies one event; axes and buttons grow to the highest number seen.
  void apply(const JoystickEvent& event);

  /// Axis value in [-1, 1] after the deadzone; 0 for an axis never reported.
  double axis(std::size_t number) const;
  bool button(std::size_t number) const;

  std::size_t axisCount() const { return axes_.size(); }
  std::size_t buttonCount() const { return buttons_.size(); }

 private:
  double deadzone_;
  std::vector<std::int16_t> axes_;
  std::vector<bool> buttons_;
};

}  // namespace teleop
}  // namespace coder
