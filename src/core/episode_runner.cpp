#include "coder/core/episode_runner.h"

#include <chrono>

namespace coder {
namespace core {

EpisodeRunner::EpisodeRunner(Env* env, int max_steps) : env_(env), max_steps_(max_steps) {}

EpisodeOutcome EpisodeRunner::run(std::uint64_t seed, const Chooser& choose, bool is_demo,
                                  std::uint32_t episode_id, const StepHook& on_step) {
  const auto start = std::chrono::steady_clock::now();
  env_->reset(seed);
  EpisodeOutcome outcome;
  std::vector<std::uint8_t> obs = env_->observation();
  for (int step = 0; step < max_steps_; ++step) {
    Action action = choose(obs);
    const bool human = env_->intervene(&action);
    const StepResult result = env_->step(action);
    const bool capped = step + 1 == max_steps_;
    Transition t;
    t.channels = env_->channels();
    t.height = env_->height();
    t.width = env_->width();
    t.obs = std::move(obs);
    t.next_obs = env_->observation();
    t.action = action;
    t.reward = result.reward;
    t.done = result.done || capped;
    t.terminal = result.terminal;
    t.is_demo = is_demo || human;
    t.episode_id = episode_id;
    t.step = static_cast<std::uint32_t>(step);
    outcome.episode_return += result.reward;
    outcome.success = outcome.success || result.success;
    outcome.steps = step + 1;
    outcome.interventions += human ? 1 : 0;
    obs = t.next_obs;
    if (on_step) {
      on_step(t);
    }
    if (t.done) {
      break;
    }
  }
  outcome.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace core
}  // namespace coder
