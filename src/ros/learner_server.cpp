#include "coder/ros/learner_server.h"

#include <ros/package.h>
#include <sys/stat.h>

#include <coder/PolicyWeights.h>
#include <coder/TrainingStats.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "coder/core/atomic_file.h"
#include "coder/core/critic_watch.h"
#include "coder/core/csv_log.h"
#include "coder/core/error.h"
#include "coder/core/metrics.h"
#include "coder/learning/torch_runtime.h"
#include "coder/ros/conversions.h"

namespace coder {
namespace bridge {

LearnerServer::LearnerServer(ros::NodeHandle nh, ros::NodeHandle private_nh) : nh_(nh) {
  std::string config_path;
  private_nh.param<std::string>("config", config_path,
                                ros::package::getPath("coder") + "/config/coder.yaml");
  config_ = core::CoderConfig::load(config_path);
  // Overrides of the file for one run (train.launch precision:=, updates_per_step:=,
  // demo_fraction:=).
  std::string precision;
  private_nh.param<std::string>("precision", precision, "");
  if (!precision.empty()) {
    const std::string error = core::CoderConfig::precisionError(precision);
    if (!error.empty()) {
      throw ConfigError("parameter " + private_nh.resolveName("precision") + ": " + error +
                        " (or empty for the config's)");
    }
    config_.precision = precision;
  }
  const auto override_real = [&](const std::string& name, double max, double* target) {
    double value = -1.0;
    private_nh.param(name, value, -1.0);
    if (value == -1.0) {
      return;
    }
    if (!(value >= 0.0 && value <= max)) {
      std::ostringstream msg;
      msg << "parameter " << private_nh.resolveName(name) << ": " << value << " is outside [0, "
          << max << "] (or -1 for the config's)";
      throw ConfigError(msg.str());
    }
    *target = value;
  };
  override_real("updates_per_step", core::SacConfig::kMaxUpdatesPerStep,
                &config_.sac.updates_per_step);
  override_real("demo_fraction", 1.0, &config_.replay.demo_fraction);
  const std::string asked = config_.precision;
  config_.precision = learning::TorchRuntime::resolvePrecision(config_.precision, config_.device);
  ROS_INFO_STREAM("learner: " << learning::TorchRuntime::describe() << ", precision "
                              << config_.precision << (asked == "auto" ? " (auto)" : "") << ", "
                              << config_.sac.updates_per_step << " updates per step, "
                              << config_.replay.demo_fraction << " of each batch from the demos");
  const std::string warning = learning::TorchRuntime::precisionWarning(config_.precision);
  if (!warning.empty()) {
    ROS_WARN_STREAM("learner: " << warning << " (config " << config_path << ")");
  }
  private_nh.param<std::string>("run_dir", run_dir_, "/tmp/coder_run");
  private_nh.param("demos", demos_, 10);
  private_nh.param("publish_every", publish_every_, 100);
  private_nh.param("checkpoint_every", checkpoint_every_, 500);
  private_nh.param("stats_every", stats_every_, 50);
  if (publish_every_ < 1 || checkpoint_every_ < 1 || stats_every_ < 1 || demos_ < 0) {
    throw ConfigError(
        "learner: ~publish_every, ~checkpoint_every and ~stats_every must be >= 1, ~demos >= 0");
  }
  ::mkdir(run_dir_.c_str(), 0755);
  agent_ = std::make_unique<learning::SacAgent>(config_);
  const std::string ckpt = run_dir_ + "/learner_checkpoint.pt";
  if (std::ifstream(ckpt).good()) {
    agent_->load(ckpt);
    ROS_INFO_STREAM("learner: resumed from "
                    << ckpt << " at " << agent_->updates()
                    << " updates (pre-trained: " << (agent_->pretrained() ? "yes" : "no") << ")");
  }
  // A learner that died between checkpoints does again the updates after the
  // last one, and pre-training if it had not finished: their rows go.
  const std::size_t dropped =
      core::CsvLog::keepRowsUpTo(run_dir_ + "/train.csv", static_cast<double>(agent_->updates())) +
      (agent_->pretrained() ? 0 : core::CsvLog::keepRows(run_dir_ + "/pretrain.csv", 0));
  if (dropped > 0) {
    ROS_INFO_STREAM("learner: dropped " << dropped << " log rows written after the checkpoint");
  }
  train_csv_ = std::make_unique<core::CsvLog>(run_dir_ + "/train.csv", core::kTrainLogColumns);
  pretrain_csv_ =
      std::make_unique<core::CsvLog>(run_dir_ + "/pretrain.csv", "iteration,loss,accuracy,elapsed");
  policy_pub_ = nh_.advertise<coder::PolicyWeights>("learner/policy", 1, /*latch=*/true);
  stats_pub_ = nh_.advertise<coder::TrainingStats>("learner/stats", 10);
}

LearnerServer::~LearnerServer() {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    stopping_ = true;
  }
  queue_cv_.notify_all();
  if (prefetcher_.joinable()) {
    prefetcher_.join();
  }
}

void LearnerServer::prefetchLoop() {
  std::mt19937_64 rng(static_cast<std::uint64_t>(config_.seed) + 99);
  while (ros::ok()) {
    {
      std::unique_lock<std::mutex> lock(queue_mutex_);
      queue_cv_.wait(lock, [this] { return stopping_ || queue_.size() < 2; });
      if (stopping_) {
        return;
      }
    }
    try {
      core::Batch b = store_.sample(static_cast<std::size_t>(config_.sac.batch_size), -1.0, &rng);
      std::lock_guard<std::mutex> lock(queue_mutex_);
      queue_.push_back(std::move(b));
    } catch (const Error& e) {
      ROS_WARN_STREAM_THROTTLE(10.0, "learner: sampling failed, retrying: " << e.what());
      ros::WallDuration(0.5).sleep();
    }
    queue_cv_.notify_all();
  }
}

core::Batch LearnerServer::nextBatch() {
  std::unique_lock<std::mutex> lock(queue_mutex_);
  queue_cv_.wait(lock, [this] { return stopping_ || !queue_.empty() || !ros::ok(); });
  if (queue_.empty()) {
    throw Error("learner stopping");
  }
  core::Batch b = std::move(queue_.front());
  queue_.pop_front();
  queue_cv_.notify_all();
  return b;
}

void LearnerServer::publishPolicy() {
  coder::PolicyWeights msg;
  msg.header.stamp = ros::Time::now();
  msg.version = ++version_;
  msg.updates = static_cast<std::uint64_t>(agent_->updates());
  msg.format = "coder-policy-1";
  msg.data = agent_->exportPolicy(msg.version);
  policy_pub_.publish(msg);
  // The newest policy on disk too, for eval.launch.
  core::AtomicFile::write(run_dir_ + "/policy.pt", std::string(msg.data.begin(), msg.data.end()));
}

void LearnerServer::checkpoint() { agent_->save(run_dir_ + "/learner_checkpoint.pt"); }

void LearnerServer::run() {
  RosReplayStore::waitForServices(600.0);
  ROS_INFO("learner: waiting for %d demonstration episodes in the replay buffer", demos_);
  while (ros::ok() && store_.demoEpisodes() < static_cast<std::uint64_t>(demos_)) {
    stats_pub_.publish(trainingStats("waiting_for_demos", 0, 0, {}));
    ros::WallDuration(1.0).sleep();
  }
  if (!ros::ok()) {
    return;
  }
  std::mt19937_64 rng(static_cast<std::uint64_t>(config_.seed) + 7);
  if (config_.pretrain.enabled && !agent_->pretrained() && demos_ > 0) {
    const int total = config_.pretrain.iterations;
    for (int i = 1; i <= total && ros::ok(); ++i) {
      const core::Metrics m = agent_->pretrainStep(
          store_.sampleDemoFrames(static_cast<std::size_t>(config_.pretrain.batch_size), &rng));
      if (i % 100 == 0 || i == total) {
        ROS_INFO("learner: pre-training %d/%d, contrastive loss %.3f, accuracy %.2f", i, total,
                 m.at("contrastive_loss"), m.at("contrastive_accuracy"));
        const coder::TrainingStats s = trainingStats("pretraining", 0, 0, m);
        stats_pub_.publish(s);
        pretrain_csv_->row() << i << "," << s.contrastive_loss << "," << s.contrastive_accuracy
                             << "," << (ros::WallTime::now() - started_).toSec() << "\n";
        pretrain_csv_->flush();
      }
    }
    agent_->finishPretraining();
    checkpoint();
  }
  publishPolicy();
  prefetcher_ = std::thread([this] { prefetchLoop(); });
  const std::uint64_t demo_steps = store_.demoTransitions();
  core::Metrics latest;
  core::CriticWatch critic_watch(config_.sac.critic_loss_window, config_.sac.critic_loss_alarm);
  ros::WallTime last_report = ros::WallTime::now();
  std::int64_t updates_at_report = agent_->updates();
  while (ros::ok()) {
    // Updates earned so far: online steps stored times the update-to-data ratio.
    // One replay/stats call per pass: the size is asked of the node.
    const std::uint64_t stored = store_.size();
    const std::uint64_t online = stored > demo_steps ? stored - demo_steps : 0;
    const auto due = static_cast<std::int64_t>(
                         std::floor(static_cast<double>(online) * config_.sac.updates_per_step)) -
                     agent_->updates();
    if (due <= 0) {
      ros::WallDuration(0.05).sleep();
      continue;
    }
    for (std::int64_t u = 0; u < due && ros::ok(); ++u) {
      for (const auto& kv : agent_->update(nextBatch())) {
        latest[kv.first] = kv.second;
      }
      const std::int64_t n = agent_->updates();
      const std::string warning = critic_watch.add(n, core::metric(latest, "critic_loss"));
      if (!warning.empty()) {
        ROS_WARN_STREAM("learner: " << warning);
      }
      if (n % publish_every_ == 0) {
        publishPolicy();
      }
      if (n % checkpoint_every_ == 0) {
        checkpoint();
      }
      if (n % stats_every_ == 0) {
        const ros::WallTime now = ros::WallTime::now();
        coder::TrainingStats s =
            trainingStats("training", static_cast<std::uint64_t>(n), online, latest);
        s.updates_per_second =
            static_cast<float>((n - updates_at_report) / (now - last_report).toSec());
        stats_pub_.publish(s);
        train_csv_->row() << core::trainLogRow(n, latest, (now - started_).toSec());
        train_csv_->flush();
        last_report = now;
        updates_at_report = n;
      }
    }
  }
  checkpoint();
}

}  // namespace bridge
}  // namespace coder
