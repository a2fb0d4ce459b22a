#include "coder/ros/demo_bag.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "coder/core/error.h"
#include "coder/ros/replay_conversions.h"

namespace coder {
namespace bridge {

std::size_t DemoBag::exportDemos(const replay::ReplayBuffer& buffer, const std::string& path) {
  const auto demos = buffer.demos();
  try {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    ros::Time stamp(1.0);
    for (const auto& t : demos) {
      coder::Transition msg = toMsg(t);
      msg.header.stamp = stamp;
      bag.write(kTopic, stamp, msg);
      stamp += ros::Duration(0.04);
    }
    bag.close();
  } catch (const rosbag::BagException& e) {
    throw Error(path + ": cannot write demo bag: " + e.what());
  }
  return demos.size();
}

std::size_t DemoBag::importDemos(const std::string& path, replay::ReplayBuffer* buffer) {
  std::size_t count = 0;
  try {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{kTopic}));
    std::vector<core::Transition> episode;
    std::size_t index = 0;
    auto flush = [&] {
      const std::uint32_t id = freshEpisodeId(episode.front().episode_id, buffer->maxEpisodeId());
      for (auto& t : episode) {
        t.episode_id = id;
      }
      count += buffer->insert(episode);
      episode.clear();
    };
    for (const rosbag::MessageInstance& m : view) {
      const auto msg = m.instantiate<coder::Transition>();
      if (!msg) {
        throw Error(path + ": message " + std::to_string(index) + " on " + kTopic +
                    " is not a coder/Transition");
      }
      core::Transition t;
      try {
        t = fromMsg(*msg);
      } catch (const InvalidInput& e) {
        throw Error(path + ": message " + std::to_string(index) + ": " + e.what());
      }
      if (!t.is_demo) {
        throw Error(path + ": message " + std::to_string(index) + " is not flagged is_demo");
      }
      if (!episode.empty() && episode.back().episode_id != t.episode_id) {
        flush();
      }
      episode.push_back(t);
      if (t.done) {  // a complete episode is stored before anything after it is read
        flush();
      }
      ++index;
    }
    if (!episode.empty()) {
      flush();
    }
  } catch (const rosbag::BagException& e) {
    throw Error(path + ": cannot read demo bag: " + e.what());
  }
  return count;
}

}  // namespace bridge
}  // namespace coder
