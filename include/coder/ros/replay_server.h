#pragma once

#include <ros/ros.h>

#include <coder/Insert.h>
#include <coder/Sample.h>
#include <coder/Stats.h>
#include <coder/Transition.h>

#include <map>
#include <memory>
#include <mutex>
#include <random>

#include "coder/replay/replay_buffer.h"

namespace coder {
namespace bridge {

/// The replay_buffer node's ROS interface over a ReplayBuffer: services
/// replay/insert (answers after the data is durable), replay/sample,
/// replay/stats, and the topic replay/demo_transitions, whose messages are
/// stored as demonstrations (so `rosbag play` of a demo bag fills it); an
/// arriving episode whose id the buffer already holds takes the next free id.
class ReplayServer {
 public:
  /// Reads ~directory, ~capacity, ~demo_fraction, ~image_size, ~channels,
  /// ~segment_mb from `private_nh`. @throws ConfigError naming a bad
  /// parameter, StorageError for an unreadable directory.
  ReplayServer(ros::NodeHandle nh, ros::NodeHandle private_nh);

  replay::ReplayBuffer& buffer() { return *buffer_; }

 private:
  bool insert(coder::Insert::Request& req, coder::Insert::Response& res);
  bool sample(coder::Sample::Request& req, coder::Sample::Response& res);
  bool stats(coder::Stats::Request& req, coder::Stats::Response& res);
  void onDemo(const coder::Transition::ConstPtr& msg);

  std::unique_ptr<replay::ReplayBuffer> buffer_;
  std::mutex rng_mutex_;
  std::mt19937_64 rng_;
  ros::ServiceServer insert_srv_, sample_srv_, stats_srv_;
  ros::Subscriber demo_sub_;
  std::map<std::uint32_t, std::uint32_t> demo_ids_;  // topic episode id -> stored id
};

}  // namespace bridge
}  // namespace coder
