#include "coder/teleop/joystick_device.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace coder {
namespace teleop {

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

JoystickDevice::JoystickDevice(std::string path, double reconnect_period)
    : path_(std::move(path)), reconnect_period_(reconnect_period) {}

JoystickDevice::~JoystickDevice() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

void JoystickDevice::say(const std::string& text) {
  if (text != message_) {
    message_ = text;
    ++messages_;
  }
}

void JoystickDevice::tryOpen() {
  fd_ = ::open(path_.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    say("joystick: cannot open " + path_ + ": " + std::strerror(errno) + "; retrying every " +
        std::to_string(reconnect_period_) + " s");
    next_attempt_ = now() + reconnect_period_;
    return;
  }
  partial_.clear();
  say("joystick: opened " + path_);
}

void JoystickDevice::lost(const std::string& why) {
  ::close(fd_);
  fd_ = -1;
  partial_.clear();
  say("joystick: lost " + path_ + " (" + why + "); reopening every " +
      std::to_string(reconnect_period_) + " s");
  next_attempt_ = now() + reconnect_period_;
}

std::vector<JoystickEvent> JoystickDevice::poll(double timeout_s) {
  std::vector<JoystickEvent> events;
  if (fd_ < 0) {
    if (now() >= next_attempt_) {
      tryOpen();
    }
    if (fd_ < 0) {
      return events;
    }
  }
  pollfd p{fd_, POLLIN, 0};
  const int n = ::poll(&p, 1, static_cast<int>(timeout_s * 1000.0));
  if (n <= 0) {
    return events;
  }
  std::uint8_t buffer[JoystickEvent::kSize * 64];
  const ssize_t got = ::read(fd_, buffer, sizeof(buffer));
  if (got == 0) {
    lost("end of stream");
    return events;
  }
  if (got < 0) {
    if (errno != EAGAIN && errno != EINTR) {
      lost(std::strerror(errno));
    }
    return events;
  }
  partial_.insert(partial_.end(), buffer, buffer + got);
  std::size_t at = 0;
  for (; at + JoystickEvent::kSize <= partial_.size(); at += JoystickEvent::kSize) {
    events.push_back(JoystickEvent::decode(partial_.data() + at));
  }
  partial_.erase(partial_.begin(), partial_.begin() + static_cast<std::ptrdiff_t>(at));
  return events;
}

}  // namespace teleop
}  // namespace coder
