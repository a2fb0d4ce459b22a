#include "coder/ros/ros_replay_store.h"

#include <coder/Insert.h>
#include <coder/Sample.h>
#include <coder/Stats.h>

#include <algorithm>

#include "coder/core/error.h"
#include "coder/ros/replay_conversions.h"

namespace coder {
namespace bridge {

namespace {

coder::ReplayStats stats() {
  coder::Stats srv;
  if (!ros::service::call("replay/stats", srv)) {
    throw Error("replay/stats is not available: is the replay_buffer node running?");
  }
  return srv.response.stats;
}

}  // namespace

void waitForNamedServices(const std::vector<std::string>& names, double timeout_s) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  for (const auto& name : names) {
    while (!ros::service::waitForService(name, ros::Duration(2.0))) {
      if (!ros::ok() || ros::WallTime::now() > deadline) {
        throw Error("service " + name + " did not appear within " + std::to_string(timeout_s) +
                    " s");
      }
      ROS_INFO_STREAM_THROTTLE(10.0, "waiting for " << name);
    }
  }
}

void RosReplayStore::waitForServices(double timeout_s) {
  waitForNamedServices({"replay/insert", "replay/sample", "replay/stats"}, timeout_s);
}

std::size_t RosReplayStore::insert(const std::vector<core::Transition>& transitions) {
  coder::Insert srv;
  for (const auto& t : transitions) {
    srv.request.transitions.push_back(toMsg(t));
  }
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(retry_limit_s_);
  double backoff = 0.1;
  while (ros::ok()) {
    if (ros::service::call("replay/insert", srv)) {
      if (!srv.response.ok) {
        throw InvalidInput("replay/insert refused: " + srv.response.message);
      }
      return srv.response.stored;
    }
    if (ros::WallTime::now() > deadline) {
      break;
    }
    ROS_WARN_STREAM_THROTTLE(
        5.0, "replay/insert unavailable; retrying " << transitions.size() << " transitions");
    ros::WallDuration(backoff).sleep();
    backoff = std::min(2.0, backoff * 2);
  }
  throw Error("replay/insert did not answer for " + std::to_string(retry_limit_s_) + " s");
}

core::Batch RosReplayStore::sample(std::size_t n, double demo_fraction,
                                   std::mt19937_64* rng) const {
  coder::Sample srv;
  srv.request.batch_size = static_cast<std::uint32_t>(n);
  srv.request.demo_fraction = static_cast<float>(demo_fraction);
  srv.request.seed = (*rng)() | 1U;
  if (!ros::service::call("replay/sample", srv)) {
    throw Error("replay/sample is not available: is the replay_buffer node running?");
  }
  if (!srv.response.ok) {
    throw Error("replay/sample refused: " + srv.response.message);
  }
  return fromMsg(srv.response.batch);
}

core::Batch RosReplayStore::sampleDemoFrames(std::size_t n, std::mt19937_64* rng) const {
  core::Batch b = sample(n, 1.0, rng);
  b.next_obs.clear();
  return b;
}

std::uint64_t RosReplayStore::demoEpisodes() const { return stats().demo_episodes; }
std::uint64_t RosReplayStore::demoTransitions() const { return stats().demo_transitions; }
std::uint64_t RosReplayStore::size() const {
  const auto s = stats();
  return s.demo_transitions + s.online_transitions;
}
std::uint64_t RosReplayStore::insertedTotal() const { return stats().inserted_total; }

}  // namespace bridge
}  // namespace coder
