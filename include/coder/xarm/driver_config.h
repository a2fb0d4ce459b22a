#pragma once

#include <array>
#include <string>

namespace coder {
namespace xarm {

/// How the driver reaches and moves the real arm (config/xarm.yaml). Positions
/// are in the arm's base frame (link_base) [m], like the simulator's.
struct DriverConfig {
  std::string robot_ip = "192.168.1.185";
  int command_port = 502;
  int report_port = 30003;
  double step_size = 0.05;    ///< [m] end-effector displacement of a full action
  double speed = 0.10;        ///< [m/s] linear speed of each step
  double acceleration = 1.0;  ///< [m/s^2]
  std::array<double, 3> box_min{
      {0.23, -0.20, 0.015}};                          ///< [m] every target is clamped into this box
  std::array<double, 3> box_max{{0.57, 0.20, 0.25}};  ///< [m]
  std::array<double, 3> home{{0.40, 0.0, 0.15}};      ///< [m] TCP position after reset
  std::array<double, 3> orientation{
      {3.14159265358979, 0.0, 0.0}};  ///< [rad] fixed roll, pitch, yaw (gripper down)
  bool push_boundary = true;          ///< also set the controller's own boundary and fence
  double boundary_margin =
      0.01;                  ///< [m] the controller's boundary is this much larger than the box
  int gripper_closed = 0;    ///< gripper position for action -1 [0, 850]
  int gripper_open = 850;    ///< gripper position for action +1 [0, 850]
  int gripper_speed = 1500;  ///< [gripper units/s]
  double gripper_max_aperture = 0.085;  ///< [m] finger distance at position 850
  double connect_timeout = 1.0;         ///< [s] per connection attempt
  double reply_timeout = 0.5;           ///< [s] per command
  double motion_timeout = 5.0;          ///< [s] a step that has not finished by then is stopped
  double gripper_timeout = 1.5;         ///< [s] longest wait for the gripper after a step
  double watchdog_timeout = 0.15;       ///< [s] report silence that counts as a lost connection

  /// @throws ConfigError naming the file and key.
  static DriverConfig load(const std::string& path);
  /// Checks relations between fields. @throws ConfigError naming `source`.
  void validate(const std::string& source) const;
};

}  // namespace xarm
}  // namespace coder
