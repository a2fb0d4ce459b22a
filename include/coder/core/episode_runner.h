#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "coder/core/env.h"
#include "coder/core/transition.h"

namespace coder {
namespace core {

/// What one episode did.
struct EpisodeOutcome {
  bool success = false;
  float episode_return = 0.0F;
  int steps = 0;
  double wall_time = 0.0;  ///< [s] reset to last step
  int interventions = 0;   ///< steps a human took over (stored as demonstrations)
};

/// Runs episodes on an Env: reset, act until done, and hand every transition
/// to the caller as it happens (to store it and to run updates in between).
class EpisodeRunner {
 public:
  using Chooser = std::function<Action(const std::vector<std::uint8_t>& obs)>;
  using StepHook = std::function<void(const Transition& transition)>;

  /// `max_steps` caps an episode whose Env never reports done.
  EpisodeRunner(Env* env, int max_steps);

  /// @param is_demo  flags the transitions as demonstrations
  /// @param on_step  called after every step; may be empty
  EpisodeOutcome run(std::uint64_t seed, const Chooser& choose, bool is_demo,
                     std::uint32_t episode_id, const StepHook& on_step);

 private:
  Env* env_;
  int max_steps_;
};

}  // namespace core
}  // namespace coder
