#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <string>

#include "coder/core/agent.h"
#include "coder/core/coder_config.h"
#include "coder/core/env.h"
#include "coder/core/episode_runner.h"
#include "coder/core/metrics.h"
#include "coder/core/transition_store.h"
#include "coder/core/update_schedule.h"

namespace coder {
namespace core {

/// How a run is composed: the method and its schedule.
struct LoopOptions {
  std::string method = "coder";  ///< coder (demos + pre-training + SAC), rad (SAC only), bc
  int demo_episodes = 10;        ///< demonstrations collected before training (coder, bc)
  bool pretrain = true;          ///< contrastive pre-training (coder only)
  int episodes =
      80;  ///< online training episodes (coder, rad); with learn false, -1 = until stopped
  int eval_every = 10;  ///< [training episodes] between evaluations (the last included); 0 = never
  int eval_episodes = 10;        ///< deterministic episodes per evaluation
  int final_eval_episodes = 30;  ///< deterministic episodes at the end
  int max_episode_steps = 1000;  ///< safety cap; the Env's own time limit normally ends episodes
  std::uint64_t seed = 0;        ///< episodes and sampling derive from it
  /// false: act only (an actor process feeding a separate learner): no
  /// pre-training, no updates, no behaviour cloning.
  bool learn = true;
  /// Episode ids of this loop are episode_id_offset modulo episode_id_stride
  /// (actor k of n acting into one replay buffer: offset k, stride n), and
  /// above every id already in the store.
  std::uint32_t episode_id_stride = 1;
  std::uint32_t episode_id_offset = 0;

  /// @throws InvalidInput naming the field for an unknown method or a bad count.
  void validate() const;
};

/// Where a run stands; saved with each checkpoint so that a run resumes.
struct LoopState {
  int demos_collected = 0;  ///< demonstration episodes stored
  bool pretrained = false;
  bool bc_trained = false;
  int episode = 0;  ///< online training episodes finished
  std::uint64_t env_steps = 0;
  std::uint32_t next_episode_id = 1;
  double update_credit = 0.0;
  bool finished = false;
  // Kept by the caller (the loop does not time itself):
  double wall_time = 0.0;               ///< [s] of the run so far, across resumes
  int first_success_episode = -1;       ///< training episode of the first success
  double first_success_wall_time = -1;  ///< [s] into the run
  /// The loop's random stream (batch sampling, warm-up actions) as text: a
  /// run resumed on a store as it stood at this checkpoint draws what the
  /// uninterrupted run would (transitions stored after the checkpoint, which
  /// a durable replay buffer keeps, change later batches). Empty in a state
  /// saved before it was kept; the stream then starts again from the seed.
  std::string rng;

  std::string toText() const;
  /// @throws Error naming `source` and the line that does not parse.
  static LoopState fromText(const std::string& text, const std::string& source);
};

/// One report per episode, evaluation or update batch, for logs and progress.
class LoopObserver {
 public:
  virtual ~LoopObserver() = default;
  /// kind: "demo", "train" or "eval".
  /// kind, index within its kind, outcome, loop state, agent updates so far.
  virtual void onEpisode(const std::string& /*kind*/, int /*index*/,
                         const EpisodeOutcome& /*outcome*/, const LoopState& /*state*/,
                         std::int64_t /*updates*/) {}
  virtual void onEvaluation(int /*after_episode*/, int /*successes*/, int /*episodes*/,
                            bool /*final*/) {}
  virtual void onPretrain(int /*iteration*/, int /*total*/, const Metrics& /*metrics*/) {}
  virtual void onUpdate(std::int64_t /*updates*/, const Metrics& /*metrics*/) {}
  /// Called when a consistent point is reached; persist `state` and the agent here.
  virtual void onCheckpoint(const LoopState& /*state*/) {}
  /// Asked after each training episode's onCheckpoint: true ends run() there,
  /// unfinished, so the observer should have persisted that checkpoint.
  virtual bool stopRequested() { return false; }
};

/// The whole CoDER procedure on one Env, in one process: demonstrations from
/// the Env's expert, contrastive pre-training on demo frames, online SAC at
/// the configured update-to-data ratio with periodic deterministic
/// evaluations, or behaviour cloning for the BC baseline. Resumes from a
/// LoopState. The ROS nodes compose the same EpisodeRunner and UpdateSchedule.
class TrainingLoop {
 public:
  TrainingLoop(Env* env, Agent* agent, TransitionStore* store, const CoderConfig& config,
               LoopOptions options, LoopObserver* observer);

  /// Runs from `state` to the end, or to the checkpoint after which the
  /// observer asked to stop (state->finished stays false); `state` is
  /// updated as it goes.
  void run(LoopState* state);

  /// Deterministic episodes on fixed seeds; returns the successes.
  int evaluate(int episodes, std::uint64_t seed_base, int after_episode, bool final);

 private:
  void collectDemos(LoopState* state);
  void pretrainEncoder(LoopState* state);
  void trainBehaviourCloning(LoopState* state);
  /// @return false when the observer asked to stop.
  bool trainOnline(LoopState* state);
  /// Records the random stream in `state` and hands it to the observer.
  void checkpoint(LoopState* state);

  Env* env_;
  Agent* agent_;
  TransitionStore* store_;
  CoderConfig config_;
  LoopOptions options_;
  LoopObserver* observer_;
  EpisodeRunner runner_;
  std::mt19937_64 rng_;
};

/// The simulator seed of scene `scene` (0-based) of the final evaluation of a
/// run trained with LoopOptions::seed `run_seed`: coder_sim_view replays the
/// exact episodes a run's final success rate counted with it.
/// @throws InvalidInput for a negative scene.
std::uint64_t finalEvaluationSeed(std::uint64_t run_seed, int scene);

}  // namespace core
}  // namespace coder
