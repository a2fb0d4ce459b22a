#pragma once

#include <ros/ros.h>

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>

#include "coder/core/coder_config.h"
#include "coder/core/csv_log.h"
#include "coder/learning/sac_agent.h"
#include "coder/ros/ros_replay_store.h"

namespace coder {
namespace bridge {

/// The learner node: waits for the demonstrations in the replay buffer,
/// pre-trains the encoder on them, then runs SAC updates at the configured
/// update-to-data ratio against the online steps the actors stored, with
/// batches prefetched by a second thread. Publishes the policy (latched,
/// versioned) on learner/policy and as ~run_dir/policy.pt, metrics on
/// learner/stats, and checkpoints to ~run_dir; on restart it resumes from the checkpoint without
/// repeating pre-training.
class LearnerServer {
 public:
  LearnerServer(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~LearnerServer();
  void run();

 private:
  void prefetchLoop();
  core::Batch nextBatch();
  void publishPolicy();
  void checkpoint();

  ros::NodeHandle nh_;
  core::CoderConfig config_;
  std::string run_dir_;
  int demos_ = 10;
  int publish_every_ = 100;
  int checkpoint_every_ = 500;
  int stats_every_ = 50;  // [updates] between learner/stats messages and train.csv rows
  std::unique_ptr<learning::SacAgent> agent_;
  RosReplayStore store_;
  std::uint64_t version_ = 0;
  ros::Publisher policy_pub_, stats_pub_;
  std::unique_ptr<core::CsvLog> train_csv_, pretrain_csv_;  // run_dir/train.csv, pretrain.csv
  ros::WallTime started_ = ros::WallTime::now();

  std::mutex queue_mutex_;
  std::condition_variable queue_cv_;
  std::deque<core::Batch> queue_;
  bool stopping_ = false;
  std::thread prefetcher_;
};

}  // namespace bridge
}  // namespace coder
