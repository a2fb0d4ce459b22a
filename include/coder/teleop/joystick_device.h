#pragma once

#include <string>
#include <vector>

#include "coder/teleop/joystick_state.h"

namespace coder {
namespace teleop {

/// A Linux joystick device (/dev/input/js*) or any file that delivers
/// js_event records (a FIFO in tests). A device that cannot be opened or
/// goes away is reopened every reconnect period; state changes are reported
/// through lastMessage(). Never throws for a missing device.
class JoystickDevice {
 public:
  JoystickDevice(std::string path, double reconnect_period);
  ~JoystickDevice();
  JoystickDevice(const JoystickDevice&) = delete;
  JoystickDevice& operator=(const JoystickDevice&) = delete;

  /// Waits up to `timeout_s` for events and returns those that arrived
  /// (possibly none). Partial records are kept for the next call.
  std::vector<JoystickEvent> poll(double timeout_s);

  bool isOpen() const { return fd_ >= 0; }
  const std::string& lastMessage() const { return message_; }
  int messageCount() const { return messages_; }

 private:
  void tryOpen();
  void lost(const std::string& why);
  void say(const std::string& text);
  std::string path_;
  double reconnect_period_;
  int fd_ = -1;
  double next_attempt_ = 0.0;
  std::vector<std::uint8_t> partial_;
  std::string message_;
  int messages_ = 0;
};

}  // namespace teleop
}  // namespace coder
