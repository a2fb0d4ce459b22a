#include "coder/ros/ros_replay_store.h"

#include "coder/core/error.h"
#include "coder/ros/replay_conversions.h"

namespace coder {
namespace bridge {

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
  insert_.call(&srv);
  if (!srv.response.ok) {
    throw InvalidInput("replay/insert refused: " + srv.response.message);
  }
  return srv.response.stored;
}

coder::ReplayStats RosReplayStore::stats() const {
  coder::Stats srv;
  stats_.call(&srv);
  return srv.response.stats;
}

core::Batch RosReplayStore::sample(std::size_t n, double demo_fraction,
                                   std::mt19937_64* rng) const {
  coder::Sample srv;
  srv.request.batch_size = static_cast<std::uint32_t>(n);
  srv.request.demo_fraction = static_cast<float>(demo_fraction);
  srv.request.seed = (*rng)() | 1U;
  sample_.call(&srv);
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
std::uint32_t RosReplayStore::maxEpisodeId() const { return stats().max_episode_id; }
std::uint64_t RosReplayStore::insertedTotal() const { return stats().inserted_total; }

}  // namespace bridge
}  // namespace coder
