#pragma once

#include <array>
#include <string>

namespace coder {
namespace teleop {

/// Which sticks and buttons do what (config/joystick/xbox.yaml). Axis and
/// button numbers are those of the Linux joystick API.
struct TeleopMapping {
  std::string device = "/dev/input/js0";
  double deadzone = 0.05;              ///< fraction of full scale read as zero
  std::array<int, 3> axes{{1, 0, 4}};  ///< axes driving dx, dy, dz
  std::array<double, 3> scales{
      {-1.0, -1.0, -1.0}};        ///< action per unit of axis (sign flips: stick up reads -1)
  int deadman_button = 4;         ///< held: the arm follows the sticks; released: one zero action
  int gripper_close_button = 2;   ///< gripper command -1 until the open button
  int gripper_open_button = 3;    ///< gripper command +1
  int start_button = 7;           ///< start an episode (demo recording)
  int end_button = 6;             ///< end the episode
  int success_button = 1;         ///< mark the task done (sparse reward on the real arm)
  int reset_button = 0;           ///< ask for an arm reset
  double rate = 10.0;             ///< [Hz] steps while the deadman is held
  double reconnect_period = 1.0;  ///< [s] between attempts to reopen a lost device

  /// @throws ConfigError naming the file and key.
  static TeleopMapping load(const std::string& path);
};

}  // namespace teleop
}  // namespace coder
