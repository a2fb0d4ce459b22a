#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "coder/core/action.h"
#include "coder/sim/sim_config.h"

namespace coder {
namespace sim {

/// What a task and its scripted expert may read of the arm (privileged state).
struct ArmReadout {
  std::array<double, 3> tcp{};  ///< [m] TCP position, base frame
  double aperture = 0.0;        ///< [m] distance between the fingers
  double step_size = 0.05;      ///< [m] displacement of a full action
};

/// MJCF contact parameters of the table and of the rigid objects on it.
/// MuJoCo's default contacts are as soft as the weld that drives the arm to
/// its target, so where the two conflict (the fingers pressing a block down)
/// the block sank up to 2 cm into the table; with these (impedance 0.99-0.999,
/// time constant 0.004 s = 2 physics steps) it sinks about 1 mm and the
/// fingers are stopped or pushed aside instead, as by a real table.
inline constexpr const char* kRigidContact = "solimp=\"0.99 0.999 0.001\" solref=\"0.004 1\"";

/// One of the paper's tasks: its objects, randomisation, success detector and
/// scripted expert. Each step in the success state pays the sparse reward 1.
class Task {
 public:
  explicit Task(const TaskConfig& config) : config_(config) {}
  virtual ~Task() = default;

  virtual std::string name() const = 0;
  /// MJCF elements (bodies, sites) added to the scene's worldbody.
  virtual std::string sceneXml() const = 0;
  /// Looks up the ids of its objects in the compiled model.
  virtual void bind(const mjModel* m) = 0;
  /// Places the objects (and goal) from `rng` within the configured ranges;
  /// resets the expert. Called before mj_forward.
  virtual void reset(mjModel* m, mjData* d, std::mt19937_64* rng) = 0;
  virtual bool success(const mjModel* m, const mjData* d, const ArmReadout& arm) const = 0;
  /// The scripted expert's next action from privileged state.
  virtual core::Action expert(const mjModel* m, const mjData* d, const ArmReadout& arm) = 0;
  /// Goal position for display, when the task has one.
  virtual std::array<double, 3> goal(const mjModel* m, const mjData* d) const = 0;
  /// Whether the expert grasps with the shared pick-and-lift script, the one
  /// config().grasp_hold_steps shapes.
  virtual bool hasScriptedGrasp() const { return false; }

  const TaskConfig& config() const { return config_; }

  /// The task names, as in the paper.
  static const std::vector<std::string>& names();

  /// @throws InvalidInput listing the valid names for an unknown one.
  static std::unique_ptr<Task> make(const std::string& name, const TaskConfig& config);

 protected:
  double uniform(std::mt19937_64* rng, const std::array<double, 2>& range) const {
    return std::uniform_real_distribution<double>(range[0], range[1])(*rng);
  }

 private:
  TaskConfig config_;
};

}  // namespace sim
}  // namespace coder
