#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "coder/core/action.h"
#include "coder/sim/mujoco_model.h"
#include "coder/sim/renderer.h"
#include "coder/sim/sim_config.h"
#include "coder/sim/task.h"

namespace coder {
namespace sim {

/// Outcome of one simulated step.
struct SimStep {
  float reward = 0.0F;    ///< sparse: 1 while the task is complete, else 0
  bool success = false;   ///< the task's success detector, this step
  bool terminal = false;  ///< success ended the episode (terminate_on_success)
  bool done = false;      ///< terminal or the episode length reached
  bool timeout = false;   ///< done because of the episode length
};

/// Revision of the simulated scene, written into coder_experiment's
/// summary.yaml so that results name the physics they were measured on:
/// 1 the first scene; 2 rigid table and block contacts (2026-12-16); 3 the
/// table colliding as the plane of its top (2026-12-18; renders unchanged).
/// Raise it with every change that alters what an episode does.
inline constexpr int kSceneRevision = 3;

/// The MJCF custom numeric in which a scene records its revision (from
/// revision 3 on): kSceneRevision is compiled into each program, the scene
/// into libcoder_sim, and a program run with another build's library
/// simulates that library's scene. See sceneRevisionOf().
inline constexpr const char* kSceneRevisionNumeric = "coder_scene_revision";

/// The revision a scene records (kSceneRevisionNumeric), 0 for a model that
/// records none (a scene of revision 2 or earlier). Inline on purpose: it
/// asks the model, whichever libcoder_sim built it.
inline int sceneRevisionOf(const mjModel* m) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, kSceneRevisionNumeric);
  if (id < 0 || m->numeric_size[id] < 1) {
    return 0;
  }
  return static_cast<int>(m->numeric_data[m->numeric_adr[id]]);
}

/// The MuJoCo xArm 6 with its gripper, the tray and one task's objects, two
/// rendered cameras and the task's scripted expert. The TCP follows a mocap
/// target (fixed downward orientation) that each action moves by up to
/// step_size per axis, clamped to the workspace box.
class XarmSim {
 public:
  /// Builds the scene from `sim.urdf` (relative to `package_root`) and the
  /// task. `render` false skips the GL context (physics-only use).
  /// @throws SimError naming the file for a missing URDF, InvalidInput listing
  ///         the valid tasks for an unknown task.
  XarmSim(const SimConfig& sim, const std::string& task, const TaskConfig& task_config,
          const std::string& package_root, bool render = true);

  /// Loads config/sim.yaml and config/tasks/<task>.yaml under `package_root`.
  static std::unique_ptr<XarmSim> fromPackage(const std::string& package_root,
                                              const std::string& task, bool render = true);
  /// Same, with `task_config` in place of config/tasks/<task>.yaml.
  static std::unique_ptr<XarmSim> fromPackage(const std::string& package_root,
                                              const std::string& task,
                                              const TaskConfig& task_config, bool render = true);

  /// config/tasks/<task>.yaml under `package_root`, to change before
  /// constructing a simulator with it.
  /// @throws InvalidInput listing the valid names for an unknown task;
  ///         ConfigError for a bad file.
  static TaskConfig taskConfigFromPackage(const std::string& package_root, const std::string& task);

  /// New episode: the arm at home with the gripper open, the objects placed
  /// from `seed`.
  void reset(std::uint64_t seed);

  /// @throws InvalidInput for NaN/inf or out-of-range values; nothing changes.
  SimStep step(const core::Action& action);
  /// Same, from raw numbers. @throws InvalidInput for a length other than 4.
  SimStep step(const std::vector<float>& action);

  /// Both cameras after the last step: 6 x image x image (shoulder RGB, then
  /// gripper RGB), rows top-down. Rendered once per step, on first use.
  const std::vector<std::uint8_t>& observation();

  core::Action expertAction();
  ArmReadout arm() const;
  /// [rad] joint1..joint6, then each finger's travel [m].
  std::vector<double> jointPositions() const;
  static const std::vector<std::string>& jointNames();
  std::array<double, 3> goal() const;
  std::array<double, 3> target() const { return target_; }

  int stepsTaken() const { return steps_; }
  const Task& task() const { return *task_; }
  const SimConfig& config() const { return config_; }
  const MujocoModel& mujoco() const { return *model_; }
  /// The compiled MJCF, for inspection.
  const std::string& sceneXml() const { return scene_xml_; }

 private:
  void settleHome();

  SimConfig config_;
  std::unique_ptr<Task> task_;
  std::string scene_xml_;
  std::unique_ptr<MujocoModel> model_;
  std::unique_ptr<Renderer> renderer_;
  std::mt19937_64 rng_;
  std::vector<double> home_qpos_;
  std::array<double, 3> target_{};
  int mocap_ = -1;
  int tcp_site_ = -1;
  int shoulder_camera_ = -1;
  int gripper_camera_ = -1;
  int gripper_actuator_ = -1;
  std::vector<int> joint_qpos_;
  int steps_ = 0;
  bool observation_valid_ = false;
  std::vector<std::uint8_t> observation_;
};

}  // namespace sim
}  // namespace coder
