#pragma once

#include <coder/Reset.h>
#include <coder/Step.h>
#include <ros/ros.h>

#include <memory>

#include "coder/ros/service_link.h"
#include "coder/teleop/joystick_device.h"
#include "coder/teleop/teleop.h"

namespace coder {
namespace bridge {

/// The teleop node: reads an Xbox controller through the Linux joystick API,
/// publishes sensor_msgs/Joy on `joy` and coder/TeleopCommand on
/// `teleop/command`; with ~drive_arm it also steps the arm (xarm/step) while
/// the deadman is held, sends one zero action at release, and calls
/// xarm/reset on the reset button.
class TeleopServer {
 public:
  /// Reads ~config (config/joystick/xbox.yaml), ~device, ~drive_arm.
  /// @throws ConfigError naming the file and key.
  TeleopServer(ros::NodeHandle nh, ros::NodeHandle private_nh);

 private:
  void readDevice(const ros::WallTimerEvent& event);
  void act(const ros::WallTimerEvent& event);
  void publishCommand(const teleop::TeleopOutput& out);

  teleop::TeleopMapping mapping_;
  std::unique_ptr<teleop::JoystickDevice> device_;
  teleop::JoystickState state_;
  teleop::Teleop teleop_;
  bool drive_arm_ = true;
  int seen_messages_ = 0;
  ros::NodeHandle nh_;
  ros::Publisher joy_pub_, command_pub_;
  ros::WallTimer read_timer_, act_timer_;
  // Persistent connections, one attempt per call: a joystick command is not
  // worth repeating late, the next tick sends a fresh one.
  ServiceLink<coder::Step> step_{"xarm/step", 0.0};
  ServiceLink<coder::Reset> reset_{"xarm/reset", 0.0};
};

}  // namespace bridge
}  // namespace coder
