// A demonstration given with the joystick: the episode starts on Start;
// while the deadman is held the
// actor steps the arm with the operator's actions and stores them as one
// demonstration episode; the success press counts as the task's reward.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <coder/ArmState.h>
#include <coder/EpisodeResult.h>
#include <coder/Stats.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

#include "coder/teleop/joystick_state.h"
#include "rostest_util.h"

namespace {

using coder::rostest_util::sendJoystickEvent;
using coder::rostest_util::waitFor;

using coder::teleop::JoystickEvent;

class Episodes {
 public:
  explicit Episodes(ros::NodeHandle& nh)
      : sub_(nh.subscribe("actor/episode", 10, &Episodes::on, this)) {}
  bool last(coder::EpisodeResult* out) {
    std::lock_guard<std::mutex> lock(mutex_);
    *out = last_;
    return got_;
  }
  bool connected() const { return sub_.getNumPublishers() > 0; }

 private:
  void on(const coder::EpisodeResult::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_ = *m;
    got_ = true;
  }
  std::mutex mutex_;
  coder::EpisodeResult last_;
  bool got_ = false;
  ros::Subscriber sub_;
};

coder::ReplayStats stats() {
  coder::Stats srv;
  EXPECT_TRUE(ros::service::call("replay/stats", srv));
  return srv.response.stats;
}

TEST(TeleopDemos, JoystickDemonstrationIsStoredAsADemo) {
  ros::NodeHandle nh;
  std::string device;  // the FIFO the launch file gives the teleop node too
  ASSERT_TRUE(ros::param::get("~device", device)) << "the test needs ~device";
  Episodes episodes(nh);
  ASSERT_TRUE(ros::service::waitForService("replay/stats", ros::Duration(60)));
  ASSERT_TRUE(ros::service::waitForService("xarm/step", ros::Duration(60)));
  // actor/episode is not latched: an episode reported before this test's
  // subscription has connected to the actor would be lost, so the episode
  // starts only once it has.
  ASSERT_TRUE(waitFor([&] { return episodes.connected(); }, 60.0))
      << "no actor/episode publisher connected";
  ASSERT_EQ(stats().demo_transitions, 0U);
  ASSERT_EQ(::mkfifo(device.c_str(), 0600), 0) << device;
  const int fd = ::open(device.c_str(), O_WRONLY);  // waits for the teleop node
  ASSERT_GE(fd, 0);
  sendJoystickEvent(fd, JoystickEvent::kButton, 4, 1);     // hold LB
  sendJoystickEvent(fd, JoystickEvent::kAxis, 1, -32767);  // forward
  // Start (the scene is set up) and B (the task is done), pressed and released
  // again and again: the actor may subscribe to teleop/command only after the
  // first presses, and presses before the episode starts do not count. Each
  // press is held for longer than the teleop node's period so that it sees it.
  coder::EpisodeResult r;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(60.0);
  while (!episodes.last(&r) && ros::WallTime::now() < deadline) {
    sendJoystickEvent(fd, JoystickEvent::kButton, 7, 1);
    sendJoystickEvent(fd, JoystickEvent::kButton, 1, 1);
    waitFor([] { return false; }, 0.25);
    sendJoystickEvent(fd, JoystickEvent::kButton, 7, 0);
    sendJoystickEvent(fd, JoystickEvent::kButton, 1, 0);
    waitFor([] { return false; }, 0.25);
  }
  ASSERT_TRUE(episodes.last(&r)) << "no demonstration episode was reported";
  sendJoystickEvent(fd, JoystickEvent::kButton, 4, 0);
  EXPECT_EQ(r.steps, 10U);
  EXPECT_TRUE(r.success) << "the success press was not counted";
  EXPECT_GT(r.episode_return, 0.0F);
  const coder::ReplayStats s = stats();
  EXPECT_EQ(s.demo_episodes, 1U);
  EXPECT_EQ(s.demo_transitions, 10U);
  EXPECT_EQ(s.online_transitions, 0U);
  // ... and in the demo bag, complete once the actor is done and closes it.
  std::string bag_path;
  ASSERT_TRUE(nh.getParam("/actor/demo_bag", bag_path));
  int in_bag = -1;
  waitFor(
      [&] {
        try {
          rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
          rosbag::View view(bag, rosbag::TopicQuery("/replay/demo_transitions"));
          in_bag = static_cast<int>(view.size());
        } catch (const rosbag::BagException&) {
          in_bag = -1;  // still being written
        }
        return in_bag == 10;
      },
      30.0);
  EXPECT_EQ(in_bag, 10) << bag_path;
  std::remove(bag_path.c_str());
  ::close(fd);
  std::remove(device.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  return coder::rostest_util::runTests(argc, argv, "test_teleop_demos");
}
