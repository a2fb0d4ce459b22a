#pragma once

#include <ros/ros.h>

#include <coder/PolicyWeights.h>

#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include "coder/core/agent.h"
#include "coder/core/best_policy.h"
#include "coder/core/training_loop.h"
#include "coder/learning/policy.h"
#include "coder/ros/ros_arm_env.h"
#include "coder/ros/ros_replay_store.h"

namespace coder {
namespace bridge {

/// A policy as the actor holds it: the learner's file, its publication
/// version (0: none yet) and the SAC updates behind it.
struct HeldPolicy {
  std::vector<std::uint8_t> bytes;
  std::uint64_t version = 0;
  std::uint64_t updates = 0;
};

/// The actor's agent: the newest policy received on learner/policy, sampled
/// for exploration (tanh of the mean when evaluating), uniform random actions
/// before the first policy arrives. It does not learn.
///
/// An evaluation measures one policy: from its first evaluation step until
/// the next training step, a policy that arrives waits (the newest one wins)
/// and takes over at that training step. Consecutive evaluations with no
/// training between them (the last periodic one and the final one) thus play
/// the same policy, as in coder_experiment.
class PolicyAgent : public core::Agent {
 public:
  explicit PolicyAgent(std::uint64_t seed) : rng_(seed) {}
  /// Acts with `bytes` from now on, or from the next training step while an
  /// evaluation is under way. @throws Error (naming the version) when the
  /// bytes are not a policy; the policy held before stays.
  void setPolicy(const std::vector<std::uint8_t>& bytes, std::uint64_t version,
                 std::uint64_t updates = 0);
  std::uint64_t version() const;
  /// The policy acting now (during an evaluation: the one being evaluated).
  HeldPolicy held() const;
  /// The arithmetic the current policy acts in ("fp32", "bf16"); empty before one arrives.
  std::string precision() const;

  std::array<float, 4> act(const std::vector<std::uint8_t>& obs, bool eval) override;
  core::Metrics update(const core::Batch&) override;
  core::Metrics pretrainStep(const core::Batch&) override;
  void finishPretraining() override {}
  core::Metrics behaviourCloningStep(const core::Batch&) override;
  void save(const std::string&) const override {}
  void load(const std::string&) override {}
  /// The learner's SAC updates behind the acting policy.
  std::int64_t updates() const override;
  bool pretrained() const override { return true; }

 private:
  // A loaded policy and what the actor holds of it.
  struct Slot {
    std::unique_ptr<learning::Policy> policy;
    HeldPolicy held;
  };
  mutable std::mutex mutex_;
  Slot acting_;
  Slot pending_;             // arrived during an evaluation; empty otherwise
  bool evaluating_ = false;  // since the last evaluation step
  std::mt19937_64 rng_;
};

/// The policy that did best in a run's periodic evaluations, kept as
/// `<dir>/best_policy.pt` and named in `<dir>/best_policy.txt` (episode,
/// the learner's updates, successes, episodes): the later one on a tie, as
/// coder_experiment keeps its best checkpoint. The record outlasts a restart
/// of the actor, so a later, worse evaluation never replaces a better policy.
class BestPolicyFile {
 public:
  /// Reads an earlier record from `dir`. One that cannot be read (or names a
  /// missing policy file) is moved aside to `*.unreadable`, never removed;
  /// warning() then says so.
  explicit BestPolicyFile(std::string dir);
  /// Offers the policy evaluated after `after_episode` with `successes` of
  /// `episodes`; writes it (policy first, then the record, each atomically)
  /// and returns true when it becomes the best. A policy of version 0 (none
  /// received yet: random actions) is never kept.
  bool offer(int after_episode, const HeldPolicy& policy, int successes, int episodes);
  const core::BestPolicy& best() const { return best_; }
  std::string policyPath() const { return dir_ + "/best_policy.pt"; }
  std::string recordPath() const { return dir_ + "/best_policy.txt"; }
  /// Empty, or what was wrong with the record found in `dir`.
  const std::string& warning() const { return warning_; }

 private:
  std::string dir_;
  core::BestPolicy best_;
  std::string warning_;
};

/// The actor node: collects demonstrations first when the replay buffer has
/// too few (simulator expert), then acts with the newest policy, stores every
/// transition in the replay buffer and reports each episode on
/// actor/episode, with deterministic evaluations every ~eval_every episodes.
/// One TrainingLoop with learn = false does all of it.
class ActorServer {
 public:
  ActorServer(ros::NodeHandle nh, ros::NodeHandle private_nh);
  /// Runs until ROS shuts down. @throws what the loop throws.
  void run();

 private:
  void onPolicy(const coder::PolicyWeights::ConstPtr& msg);

  ros::NodeHandle nh_;
  std::string task_;
  std::string policy_file_;     // evaluation of a saved policy instead of training
  std::string reward_source_;   // arm: the step response (simulator); teleop: the success press
  std::string demo_source_;     // expert: xarm/expert (simulator); teleop: the joystick
  bool interventions_ = false;  // the operator can take over during training (teleop/command)
  std::string log_dir_;         // episodes.csv, evals.csv and the best policy go here when set
  std::string demo_bag_;        // every stored demonstration is also written to this bag when set
  core::LoopOptions options_;
  int episode_length_ = 50;
  int image_size_ = 100;
  double image_timeout_ = 10.0;
  PolicyAgent agent_;
  ros::Subscriber policy_sub_;
  ros::Publisher episode_pub_;
  ros::Publisher marker_pub_;  // actor/result_marker: the last episode as rviz text
};

}  // namespace bridge
}  // namespace coder
