#pragma once

#include <ros/ros.h>

#include <coder/PolicyWeights.h>

#include <memory>
#include <mutex>
#include <random>
#include <string>

#include "coder/core/agent.h"
#include "coder/core/training_loop.h"
#include "coder/learning/policy.h"
#include "coder/ros/ros_arm_env.h"
#include "coder/ros/ros_replay_store.h"

namespace coder {
namespace bridge {

/// The actor's agent: the newest policy received on learner/policy, sampled
/// for exploration (tanh of the mean when evaluating), uniform random actions
/// before the first policy arrives. It does not learn.
class PolicyAgent : public core::Agent {
 public:
  explicit PolicyAgent(std::uint64_t seed) : rng_(seed) {}
  void setPolicy(const std::vector<std::uint8_t>& bytes, std::uint64_t version);
  std::uint64_t version() const;
  /// The arithmetic the current policy acts in ("fp32", "bf16"); empty before one arrives.
  std::string precision() const;

  std::array<float, 4> act(const std::vector<std::uint8_t>& obs, bool eval) override;
  core::Metrics update(const core::Batch&) override;
  core::Metrics pretrainStep(const core::Batch&) override;
  void finishPretraining() override {}
  core::Metrics behaviourCloningStep(const core::Batch&) override;
  void save(const std::string&) const override {}
  void load(const std::string&) override {}
  std::int64_t updates() const override { return static_cast<std::int64_t>(version()); }
  bool pretrained() const override { return true; }

 private:
  mutable std::mutex mutex_;
  std::unique_ptr<learning::Policy> policy_;
  std::uint64_t version_ = 0;
  std::mt19937_64 rng_;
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
  std::string policy_file_;    // evaluation of a saved policy instead of training
  std::string reward_source_;  // arm: the step response (simulator); teleop: the success press
  std::string demo_source_;    // expert: xarm/expert (simulator); teleop: the joystick
  bool interventions_ = false;
  std::string log_dir_;   // episodes.csv and evals.csv go here when set
  std::string demo_bag_;  // every stored demonstration is also written to this bag when set  // the
                          // operator can take over during training (teleop/command)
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
