#pragma once

#include <array>
#include <string>

namespace coder {
namespace sim {

/// Physics, control and rendering of the simulated xArm (config/sim.yaml).
struct SimConfig {
  std::string urdf;         ///< robot description; relative paths are from the package root
  double timestep = 0.002;  ///< [s] physics step
  int substeps = 20;        ///< physics steps per action (control period = product)
  double step_size = 0.05;  ///< [m] end-effector displacement of a full action
  std::array<double, 3> box_min{{0.23, -0.20, 0.015}};  ///< [m] workspace box, base frame
  std::array<double, 3> box_max{{0.57, 0.20, 0.25}};    ///< [m]
  std::array<double, 3> home{{0.40, 0.0, 0.15}};        ///< [m] TCP position after reset
  double finger_open = 0.04;          ///< [m] travel of each finger when fully open
  int image_size = 100;               ///< [px] square camera images
  double shoulder_fovy = 50.0;        ///< [deg] vertical field of view
  double gripper_fovy = 75.0;         ///< [deg]
  bool shadows = false;               ///< shadow maps (about 10x slower on llvmpipe)
  bool terminate_on_success = false;  ///< end the episode at its first success

  /// @throws ConfigError naming the file and key.
  static SimConfig load(const std::string& path);
};

/// One task's episode length, success threshold and randomisation ranges
/// (config/tasks/<task>.yaml). The threshold's meaning depends on the task:
/// reach [m] TCP-block distance, pickup [m] lift height, move [m] block-goal
/// distance, pull [m] displacement toward the robot, switch [rad] lever angle
/// past centre, drawer [m] opening.
struct TaskConfig {
  int episode_length = 50;  ///< [steps]
  double threshold = 0.05;
  std::array<double, 2> object_x{{0.33, 0.47}};  ///< [m] initial object position range
  std::array<double, 2> object_y{{-0.10, 0.10}};
  std::array<double, 2> goal_x{{0.30, 0.50}};  ///< [m] goal range (move only)
  std::array<double, 2> goal_y{{-0.12, 0.12}};
  /// Pickup and move only: steps the scripted expert stays at the block with
  /// the gripper closed after the step that closes it, before it lifts.
  int grasp_hold_steps = 3;

  /// @throws ConfigError naming the file and key.
  static TaskConfig load(const std::string& path);
};

}  // namespace sim
}  // namespace coder
