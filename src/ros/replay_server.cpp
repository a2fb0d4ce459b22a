#include "coder/ros/replay_server.h"

#include "coder/ros/demo_bag.h"

#include <string>

#include "coder/core/error.h"
#include "coder/ros/replay_conversions.h"

namespace coder {
namespace bridge {

namespace {

int intParam(const ros::NodeHandle& nh, const std::string& name, int fallback, int min, int max) {
  int value = fallback;
  nh.param(name, value, fallback);
  if (value < min || value > max) {
    throw ConfigError("parameter " + nh.resolveName(name) + ": " + std::to_string(value) +
                      " is outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return value;
}

}  // namespace

ReplayServer::ReplayServer(ros::NodeHandle nh, ros::NodeHandle private_nh) : rng_(1) {
  replay::ReplayOptions options;
  const char* home = std::getenv("HOME");
  private_nh.param<std::string>(
      "directory", options.directory,
      std::string(home != nullptr ? home : "/tmp") + "/.ros/coder_replay");
  options.capacity =
      static_cast<std::size_t>(intParam(private_nh, "capacity", 100000, 1, 100000000));
  private_nh.param("demo_fraction", options.demo_fraction, 0.0);
  if (!(options.demo_fraction >= 0.0 && options.demo_fraction <= 1.0)) {
    throw ConfigError("parameter " + private_nh.resolveName("demo_fraction") + ": " +
                      std::to_string(options.demo_fraction) + " is outside [0, 1]");
  }
  options.height = options.width = intParam(private_nh, "image_size", 100, 16, 1024);
  options.channels = intParam(private_nh, "channels", 6, 3, 12);
  options.segment_bytes = static_cast<std::size_t>(intParam(private_nh, "segment_mb", 64, 1, 4096))
                          << 20;
  buffer_ = std::make_unique<replay::ReplayBuffer>(options);
  for (const auto& line : buffer_->recoveryReport()) {
    ROS_WARN_STREAM("replay recovery: " << line);
  }
  const replay::ReplayCounts c = buffer_->counts();
  ROS_INFO_STREAM("replay buffer in " << options.directory << ": " << c.demo_transitions
                                      << " demo and " << c.online_transitions
                                      << " online transitions, capacity " << c.capacity);
  insert_srv_ = nh.advertiseService("replay/insert", &ReplayServer::insert, this);
  sample_srv_ = nh.advertiseService("replay/sample", &ReplayServer::sample, this);
  stats_srv_ = nh.advertiseService("replay/stats", &ReplayServer::stats, this);
  demo_sub_ = nh.subscribe("replay/demo_transitions", 100, &ReplayServer::onDemo, this);
}

bool ReplayServer::insert(coder::Insert::Request& req, coder::Insert::Response& res) {
  try {
    std::vector<core::Transition> transitions;
    transitions.reserve(req.transitions.size());
    for (std::size_t i = 0; i < req.transitions.size(); ++i) {
      try {
        transitions.push_back(fromMsg(req.transitions[i]));
      } catch (const InvalidInput& e) {
        throw InvalidInput("transitions[" + std::to_string(i) + "]: " + e.what() +
                           "; nothing was stored");
      }
    }
    const std::size_t sent = transitions.size();
    res.stored = buffer_->insert(std::move(transitions));
    res.ok = true;
    if (res.stored < sent) {
      ROS_WARN_STREAM("replay/insert: " << sent - res.stored << " of " << sent
                                        << " transitions were stored before (a request sent "
                                           "again after a restart); not stored twice");
    }
  } catch (const Error& e) {
    res.ok = false;
    res.stored = 0;
    res.message = e.what();
    ROS_ERROR_STREAM("replay/insert refused: " << e.what());
  }
  return true;
}

bool ReplayServer::sample(coder::Sample::Request& req, coder::Sample::Response& res) {
  try {
    if (req.batch_size < 1) {
      throw InvalidInput("batch_size must be at least 1");
    }
    core::Batch batch;
    if (req.seed != 0) {
      std::mt19937_64 rng(req.seed);
      batch = buffer_->sample(req.batch_size, req.demo_fraction, &rng);
    } else {
      std::lock_guard<std::mutex> lock(rng_mutex_);
      batch = buffer_->sample(req.batch_size, req.demo_fraction, &rng_);
    }
    res.batch = toMsg(batch);
    res.ok = true;
  } catch (const Error& e) {
    res.ok = false;
    res.message = e.what();
  }
  return true;
}

bool ReplayServer::stats(coder::Stats::Request&, coder::Stats::Response& res) {
  res.stats = toMsg(buffer_->counts());
  return true;
}

void ReplayServer::onDemo(const coder::Transition::ConstPtr& msg) {
  try {
    core::Transition t = fromMsg(*msg);
    if (!t.is_demo) {
      throw InvalidInput("transition on replay/demo_transitions is not flagged is_demo");
    }
    // A played episode keeps its id unless the buffer holds that id already
    // (a bag played into a buffer with demos of its own).
    std::uint32_t& id = demo_ids_[t.episode_id];
    if (t.step == 0 || id == 0) {
      id = DemoBag::freshEpisodeId(t.episode_id, buffer_->maxEpisodeId());
    }
    t.episode_id = id;
    buffer_->insert(std::vector<core::Transition>{std::move(t)});
  } catch (const Error& e) {
    ROS_ERROR_STREAM("replay/demo_transitions: dropped episode " << msg->episode_id << " step "
                                                                 << msg->step << ": " << e.what());
  }
}

}  // namespace bridge
}  // namespace coder
