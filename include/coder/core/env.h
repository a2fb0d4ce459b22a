#pragma once

#include <cstdint>
#include <vector>

#include "coder/core/action.h"

namespace coder {
namespace core {

/// Outcome of one environment step.
struct StepResult {
  float reward = 0.0F;    ///< sparse task reward
  bool success = false;   ///< the task's success detector
  bool done = false;      ///< the episode ended (terminal or time limit)
  bool terminal = false;  ///< the task ended it; false on a time limit
};

/// What the learning loop acts on: the simulator in-process, or the robot
/// through ROS. Observations are both cameras stacked on channels,
/// channels x height x width uint8.
class Env {
 public:
  virtual ~Env() = default;
  /// Starts an episode; `seed` randomises it where the env can.
  virtual void reset(std::uint64_t seed) = 0;
  /// @throws InvalidInput for an invalid action, with nothing changed.
  virtual StepResult step(const Action& action) = 0;
  /// The observation after the last reset or step.
  virtual const std::vector<std::uint8_t>& observation() = 0;
  virtual int channels() const = 0;
  virtual int height() const = 0;
  virtual int width() const = 0;
  /// Whether expertAction() is available (scripted expert or teleoperation).
  virtual bool hasExpert() const { return false; }
  /// The demonstrator's action for the current state.
  virtual Action expertAction();
  /// Human takeover: when an operator is steering right now, replaces
  /// `action` with theirs and returns true; the step is then stored as a
  /// demonstration. The default never intervenes.
  virtual bool intervene(Action* /*action*/) { return false; }
};

}  // namespace core
}  // namespace coder
