#include "coder/ros/actor_server.h"

#include <coder/EpisodeResult.h>
#include <rosbag/bag.h>
#include <visualization_msgs/Marker.h>

#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <vector>

#include "coder/core/atomic_file.h"
#include "coder/core/csv_log.h"
#include "coder/core/error.h"
#include "coder/ros/demo_bag.h"
#include "coder/ros/replay_conversions.h"

namespace coder {
namespace bridge {

void PolicyAgent::setPolicy(const std::vector<std::uint8_t>& bytes, std::uint64_t version,
                            std::uint64_t updates) {
  auto policy = std::make_unique<learning::Policy>(
      learning::Policy::fromBytes(bytes, "learner/policy version " + std::to_string(version)));
  std::lock_guard<std::mutex> lock(mutex_);
  Slot& slot = evaluating_ ? pending_ : acting_;
  slot.policy = std::move(policy);
  slot.held = HeldPolicy{bytes, version, updates};
}

std::uint64_t PolicyAgent::version() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return acting_.held.version;
}

std::int64_t PolicyAgent::updates() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<std::int64_t>(acting_.held.updates);
}

HeldPolicy PolicyAgent::held() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return acting_.held;
}

std::string PolicyAgent::precision() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return acting_.policy ? acting_.policy->precision() : std::string();
}

std::array<float, 4> PolicyAgent::act(const std::vector<std::uint8_t>& obs, bool eval) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (eval) {
    evaluating_ = true;
  } else if (evaluating_) {
    evaluating_ = false;
    if (pending_.policy) {
      acting_ = std::move(pending_);
      pending_ = Slot();
    }
  }
  if (!acting_.policy) {
    std::uniform_real_distribution<float> u(-1.0F, 1.0F);
    return {u(rng_), u(rng_), u(rng_), u(rng_)};
  }
  return acting_.policy->act(obs, !eval);
}

core::Metrics PolicyAgent::update(const core::Batch&) {
  throw Error("the actor does not learn; updates run in the learner node");
}
core::Metrics PolicyAgent::pretrainStep(const core::Batch&) {
  throw Error("the actor does not learn; pre-training runs in the learner node");
}
core::Metrics PolicyAgent::behaviourCloningStep(const core::Batch&) {
  throw Error("the actor does not learn; behaviour cloning runs in the learner node");
}

BestPolicyFile::BestPolicyFile(std::string dir) : dir_(std::move(dir)) {
  if (!std::ifstream(recordPath()).good()) {
    return;
  }
  try {
    best_ = core::BestPolicy::fromText(core::AtomicFile::read(recordPath()), recordPath());
    if (!best_.empty() && !std::ifstream(policyPath()).good()) {
      throw Error(recordPath() + " names a policy, but " + policyPath() + " is missing");
    }
    return;
  } catch (const Error& e) {
    warning_ = e.what();
  }
  // Moved aside, not removed: whatever it held is still there to look at,
  // and a file moved aside before is not overwritten (.unreadable.2, ...).
  best_ = core::BestPolicy();
  for (const std::string& path : {recordPath(), policyPath()}) {
    if (!std::ifstream(path).good()) {
      continue;
    }
    std::string aside = path + ".unreadable";
    for (int n = 2; std::ifstream(aside).good(); ++n) {
      aside = path + ".unreadable." + std::to_string(n);
    }
    if (std::rename(path.c_str(), aside.c_str()) != 0) {
      throw Error("cannot move " + path + " aside to " + aside);
    }
  }
  warning_ += "; moved aside to *.unreadable, and the best policy is kept anew";
}

bool BestPolicyFile::offer(int after_episode, const HeldPolicy& policy, int successes,
                           int episodes) {
  if (policy.version == 0 || policy.bytes.empty()) {
    return false;
  }
  // Kept in memory only once both files are written.
  core::BestPolicy next = best_;
  if (!next.offer(after_episode, static_cast<std::int64_t>(policy.updates), successes, episodes)) {
    return false;
  }
  core::AtomicFile::write(policyPath(), std::string(policy.bytes.begin(), policy.bytes.end()));
  core::AtomicFile::write(recordPath(), next.toText());
  best_ = next;
  return true;
}

namespace {

// Publishes each episode and logs a line a person can read.
class EpisodeReporter : public core::LoopObserver {
 public:
  /// `log_dir` non-empty: also append episodes.csv and evals.csv there (the
  /// columns of coder_experiment's, so scripts/plot_runs.py draws both).
  EpisodeReporter(ros::Publisher* pub, ros::Publisher* marker_pub, std::string task,
                  PolicyAgent* agent, const std::string& log_dir)
      : pub_(pub), marker_pub_(marker_pub), task_(std::move(task)), agent_(agent) {
    if (!log_dir.empty()) {
      ::mkdir(log_dir.c_str(), 0755);
      episodes_ = std::make_unique<core::CsvLog>(
          log_dir + "/episodes.csv",
          "kind,index,success,return,steps,wall_time,env_steps,updates,elapsed");
      evals_ = std::make_unique<core::CsvLog>(
          log_dir + "/evals.csv", "after_episode,successes,episodes,rate,final,updates,elapsed");
      try {
        best_ = std::make_unique<BestPolicyFile>(log_dir);
      } catch (const Error& e) {
        ROS_ERROR_STREAM("actor: the best policy is not kept in this run: " << e.what());
      }
      if (best_ && !best_->warning().empty()) {
        ROS_ERROR_STREAM("actor: " << best_->warning());
      } else if (best_ && !best_->best().empty()) {
        ROS_INFO("actor: the best policy so far (%s) did %d/%d after episode %d",
                 best_->policyPath().c_str(), best_->best().successes(), best_->best().episodes(),
                 best_->best().episode());
      }
    }
  }

  void onEpisode(const std::string& kind, int index, const core::EpisodeOutcome& o,
                 const core::LoopState& state, std::int64_t updates) override {
    coder::EpisodeResult r;
    r.header.stamp = ros::Time::now();
    r.task = task_;
    r.episode = static_cast<std::uint32_t>(index);
    r.evaluation = kind == "eval";
    r.success = o.success;
    r.episode_return = o.episode_return;
    r.steps = static_cast<std::uint32_t>(o.steps);
    r.wall_time = static_cast<float>(o.wall_time);
    r.policy_version = agent_->version();
    pub_->publish(r);
    publishMarker(kind, index, o);
    if (episodes_) {
      episodes_->row() << kind << "," << index << "," << (o.success ? 1 : 0) << ","
                       << o.episode_return << "," << o.steps << "," << o.wall_time << ","
                       << state.env_steps << "," << updates << "," << elapsed() << "\n";
      episodes_->flush();
    }
    ROS_INFO("%s episode %d: success %d, return %.0f, %d steps, %.1f s, policy version %llu",
             kind.c_str(), index, o.success ? 1 : 0, o.episode_return, o.steps, o.wall_time,
             static_cast<unsigned long long>(r.policy_version));
  }
  void onEvaluation(int after, int successes, int episodes, bool final) override {
    // The policy every episode of this evaluation played (PolicyAgent holds it).
    const HeldPolicy policy = agent_->held();
    if (evals_) {
      evals_->row() << after << "," << successes << "," << episodes << ","
                    << (episodes > 0 ? static_cast<double>(successes) / episodes : 0.0) << ","
                    << (final ? 1 : 0) << "," << policy.updates << "," << elapsed() << "\n";
      evals_->flush();
    }
    std::string kept;
    if (best_ && !final) {
      try {
        if (best_->offer(after, policy, successes, episodes)) {
          kept = ", the best so far: kept as " + best_->policyPath();
        }
      } catch (const Error& e) {
        ROS_ERROR_STREAM("actor: could not keep the best policy: " << e.what());
      }
    }
    ROS_INFO(
        "%sevaluation after %d episodes: %d/%d successes (policy version %llu, %llu updates)%s",
        final ? "final " : "", after, successes, episodes,
        static_cast<unsigned long long>(policy.version),
        static_cast<unsigned long long>(policy.updates), kept.c_str());
    if (final && best_ && !best_->best().empty()) {
      const core::BestPolicy& b = best_->best();
      ROS_INFO(
          "actor: the best policy of the periodic evaluations did %d/%d after episode %d "
          "(%lld updates): %s (in the simulator: roslaunch coder eval.launch task:=%s "
          "policy:=%s)",
          b.successes(), b.episodes(), b.episode(), static_cast<long long>(b.updates()),
          best_->policyPath().c_str(), task_.c_str(), best_->policyPath().c_str());
    }
  }

 private:
  // The last episode's result as text above the workspace, for rviz.
  void publishMarker(const std::string& kind, int index, const core::EpisodeOutcome& o) {
    visualization_msgs::Marker m;
    m.header.stamp = ros::Time::now();
    m.header.frame_id = "link_base";
    m.ns = "episode";
    m.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.position.x = 0.40;
    m.pose.position.z = 0.62;
    m.pose.orientation.w = 1.0;
    m.scale.z = 0.04;
    m.color.a = 1.0F;
    m.color.r = o.success ? 0.2F : 1.0F;
    m.color.g = o.success ? 1.0F : 0.3F;
    m.color.b = 0.2F;
    char text[160];
    std::snprintf(text, sizeof(text), "%s %s episode %d: %s, return %.0f, policy v%llu",
                  task_.c_str(), kind.c_str(), index, o.success ? "success" : "no success",
                  o.episode_return, static_cast<unsigned long long>(agent_->version()));
    m.text = text;
    marker_pub_->publish(m);
  }

  double elapsed() const { return (ros::WallTime::now() - start_).toSec(); }

  ros::Publisher* pub_;
  ros::Publisher* marker_pub_;
  std::string task_;
  std::unique_ptr<core::CsvLog> episodes_, evals_;
  std::unique_ptr<BestPolicyFile> best_;  // with a log directory
  ros::WallTime start_ = ros::WallTime::now();
  PolicyAgent* agent_;
};

// The replay buffer node, and every demonstration stored also written to a
// bag of coder/Transition on replay/demo_transitions (DemoBag's format:
// `rosbag play` of it fills any replay_buffer).
class RecordingStore : public core::TransitionStore {
 public:
  RecordingStore(RosReplayStore* store, const std::string& bag_path) : store_(store) {
    if (!bag_path.empty()) {
      try {
        bag_.open(bag_path, rosbag::bagmode::Write);
      } catch (const rosbag::BagException& e) {
        throw Error("actor: cannot write the demo bag " + bag_path + ": " + e.what());
      }
      recording_ = true;
    }
  }
  std::size_t insert(const std::vector<core::Transition>& transitions) override {
    const std::size_t n = store_->insert(transitions);
    if (recording_) {
      const ros::Time now = ros::Time::now();
      for (const auto& t : transitions) {
        if (t.is_demo) {
          bag_.write(DemoBag::kTopic, now, toMsg(t));
        }
      }
    }
    return n;
  }
  core::Batch sample(std::size_t n, double demo_fraction, std::mt19937_64* rng) const override {
    return store_->sample(n, demo_fraction, rng);
  }
  core::Batch sampleDemoFrames(std::size_t n, std::mt19937_64* rng) const override {
    return store_->sampleDemoFrames(n, rng);
  }
  std::uint32_t maxEpisodeId() const override { return store_->maxEpisodeId(); }
  std::uint64_t demoEpisodes() const override { return store_->demoEpisodes(); }
  std::uint64_t demoTransitions() const override { return store_->demoTransitions(); }
  std::uint64_t size() const override { return store_->size(); }

 private:
  RosReplayStore* store_;
  rosbag::Bag bag_;
  bool recording_ = false;
};

}  // namespace

ActorServer::ActorServer(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), agent_(static_cast<std::uint64_t>(private_nh.param("seed", 0)) + 1) {
  private_nh.param<std::string>("task", task_, "pickup");
  options_.method = "coder";
  options_.learn = false;
  options_.pretrain = false;
  private_nh.param("demos", options_.demo_episodes, 10);
  private_nh.param("episodes", options_.episodes, -1);
  private_nh.param("eval_every", options_.eval_every, 10);
  private_nh.param("eval_episodes", options_.eval_episodes, 10);
  private_nh.param("final_eval_episodes", options_.final_eval_episodes, 30);
  int seed = 0;
  private_nh.param("seed", seed, 0);
  options_.seed = static_cast<std::uint64_t>(seed);
  // Several actors into one replay buffer (train_scaleout.launch) take
  // disjoint episode ids: actor k of n uses ids k modulo n.
  int actors = 1;
  int actor_index = 0;
  private_nh.param("actors", actors, 1);
  private_nh.param("actor_index", actor_index, 0);
  if (actors < 1 || actor_index < 0 || actor_index >= actors) {
    throw ConfigError("parameters " + private_nh.resolveName("actor_index") + " (" +
                      std::to_string(actor_index) + ") and " + private_nh.resolveName("actors") +
                      " (" + std::to_string(actors) + "): need 0 <= actor_index < actors");
  }
  options_.episode_id_stride = static_cast<std::uint32_t>(actors);
  options_.episode_id_offset = static_cast<std::uint32_t>(actor_index);
  private_nh.param("episode_length", episode_length_, 50);
  private_nh.param("image_size", image_size_, 100);
  private_nh.param("image_timeout", image_timeout_, 10.0);
  private_nh.param<std::string>("policy_file", policy_file_, "");
  private_nh.param<std::string>("reward_source", reward_source_, "arm");
  private_nh.param<std::string>("demo_source", demo_source_, "expert");
  private_nh.param("interventions", interventions_, false);
  private_nh.param<std::string>("log_dir", log_dir_, "");
  private_nh.param<std::string>("demo_bag", demo_bag_, "");
  const auto require = [&](const char* name, const std::string& value, const std::string& a,
                           const std::string& b) {
    if (value != a && value != b) {
      throw ConfigError("parameter " + private_nh.resolveName(name) + ": '" + value +
                        "' is not one of " + a + ", " + b);
    }
  };
  require("reward_source", reward_source_, "arm", "teleop");
  require("demo_source", demo_source_, "expert", "teleop");
  if (!policy_file_.empty()) {
    // Evaluation only: the saved policy, no demonstrations, no training episodes.
    const auto policy = learning::Policy::fromFile(policy_file_);
    const std::string bytes = core::AtomicFile::read(policy_file_);
    agent_.setPolicy(std::vector<std::uint8_t>(bytes.begin(), bytes.end()), policy.version());
    options_.demo_episodes = 0;
    options_.episodes = 0;
    ROS_INFO_STREAM("actor: evaluating " << policy_file_ << " (version " << policy.version() << ", "
                                         << policy.precision() << ") over "
                                         << options_.final_eval_episodes << " episodes");
  }
  options_.validate();
  episode_pub_ = nh_.advertise<coder::EpisodeResult>("actor/episode", 10);
  marker_pub_ = nh_.advertise<visualization_msgs::Marker>("actor/result_marker", 1, /*latch=*/true);
  policy_sub_ = nh_.subscribe("learner/policy", 1, &ActorServer::onPolicy, this);
}

void ActorServer::onPolicy(const coder::PolicyWeights::ConstPtr& msg) {
  try {
    agent_.setPolicy(msg->data, msg->version, msg->updates);
    ROS_INFO_STREAM("actor: acting with policy version " << msg->version << " (" << msg->updates
                                                         << " updates, acting in "
                                                         << agent_.precision() << ")");
  } catch (const Error& e) {
    ROS_ERROR_STREAM("actor: ignoring policy version " << msg->version << ": " << e.what());
  }
}

void ActorServer::run() {
  const bool evaluating = !policy_file_.empty();
  if (!evaluating) {
    RosReplayStore::waitForServices(600.0);
  }
  waitForNamedServices({"xarm/reset", "xarm/step"}, 600.0);
  RosArmEnv env(nh_, task_, episode_length_, image_size_, image_timeout_);
  env.useTeleop(reward_source_ == "teleop", demo_source_ == "teleop", interventions_);
  RosReplayStore replay;
  RecordingStore store(&replay, demo_bag_);
  EpisodeReporter reporter(&episode_pub_, &marker_pub_, task_, &agent_, log_dir_);
  core::CoderConfig config;
  core::TrainingLoop loop(&env, &agent_, &store, config, options_, &reporter);
  core::LoopState state;
  state.demos_collected = evaluating ? 0 : static_cast<int>(store.demoEpisodes());
  ROS_INFO_STREAM("actor: task " << task_ << ", " << state.demos_collected << "/"
                                 << options_.demo_episodes
                                 << " demonstrations in the replay buffer");
  ros::Timer watchdog = nh_.createTimer(ros::Duration(5.0), [this](const ros::TimerEvent&) {
    if (agent_.version() > 0 && policy_sub_.getNumPublishers() == 0) {
      ROS_WARN_THROTTLE(60.0, "actor: the learner is gone; acting with policy version %llu",
                        static_cast<unsigned long long>(agent_.version()));
    }
  });
  loop.run(&state);
}

}  // namespace bridge
}  // namespace coder
