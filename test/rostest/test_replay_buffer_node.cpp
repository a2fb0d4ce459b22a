// The replay_buffer node: insert (acknowledged after storage), stats, sample,
// rejection of invalid transitions, and demos arriving on the topic.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <coder/Insert.h>
#include <coder/Sample.h>
#include <coder/Stats.h>

#include "rostest_util.h"

namespace {

coder::Transition transition(std::uint32_t episode, std::uint32_t step, bool demo) {
  coder::Transition t;
  t.height = t.width = 16;
  t.channels = 6;
  t.obs.assign(6 * 16 * 16, static_cast<std::uint8_t>(step));
  t.next_obs.assign(6 * 16 * 16, static_cast<std::uint8_t>(step + 1));
  t.action.dx = 0.5F;
  t.action.gripper = -1.0F;
  t.is_demo = demo;
  t.episode_id = episode;
  t.step = step;
  return t;
}

coder::ReplayStats stats() {
  coder::Stats srv;
  EXPECT_TRUE(ros::service::call("replay/stats", srv));
  return srv.response.stats;
}

TEST(ReplayBufferNode, InsertStatsSampleAndRejection) {
  ASSERT_TRUE(ros::service::waitForService("replay/insert", ros::Duration(20)));
  ASSERT_TRUE(ros::service::waitForService("replay/stats", ros::Duration(20)));
  coder::Insert insert;
  for (std::uint32_t s = 0; s < 5; ++s) {
    insert.request.transitions.push_back(transition(1, s, s < 3));
  }
  insert.request.transitions[2].reward = 1.0F;  // the demo earns a reward, the online steps none
  ASSERT_TRUE(ros::service::call("replay/insert", insert));
  EXPECT_TRUE(insert.response.ok) << insert.response.message;
  EXPECT_EQ(insert.response.stored, 5U);
  coder::ReplayStats s = stats();
  EXPECT_EQ(s.demo_transitions, 3U);
  EXPECT_EQ(s.online_transitions, 2U);
  EXPECT_EQ(s.capacity, 1000U);
  // Every record holds at least its next frame (a step continuing its
  // episode shares its first frame with the step before).
  EXPECT_GT(s.disk_bytes, 5U * 6 * 16 * 16);

  coder::Sample sample;
  sample.request.batch_size = 32;
  sample.request.demo_fraction = 0.5F;
  sample.request.seed = 7;
  ASSERT_TRUE(ros::service::call("replay/sample", sample));
  ASSERT_TRUE(sample.response.ok) << sample.response.message;
  EXPECT_EQ(sample.response.batch.batch_size, 32U);
  EXPECT_EQ(sample.response.batch.obs.size(), 32U * 6 * 16 * 16);
  int demos = 0;
  for (auto d : sample.response.batch.is_demo) {
    demos += d;
  }
  EXPECT_EQ(demos, 16);
  EXPECT_EQ(sample.response.batch.rewarded, sample.response.batch.is_demo)
      << "the batch says which transitions come from an episode that earned a reward";

  coder::Insert bad;
  bad.request.transitions = {transition(2, 0, false), transition(2, 1, false)};
  bad.request.transitions[1].action.dy = std::numeric_limits<float>::quiet_NaN();
  ASSERT_TRUE(ros::service::call("replay/insert", bad));
  EXPECT_FALSE(bad.response.ok);
  EXPECT_NE(bad.response.message.find("transitions[1]: action.dy: value is NaN"), std::string::npos)
      << bad.response.message;
  bad.request.transitions = {transition(3, 0, false)};
  bad.request.transitions[0].obs.resize(10);
  ASSERT_TRUE(ros::service::call("replay/insert", bad));
  EXPECT_FALSE(bad.response.ok);
  EXPECT_NE(bad.response.message.find("transition.obs"), std::string::npos);
  EXPECT_EQ(stats().online_transitions, 2U) << "nothing partial is stored";

  sample.request.batch_size = 0;
  ASSERT_TRUE(ros::service::call("replay/sample", sample));
  EXPECT_FALSE(sample.response.ok);
}

TEST(ReplayBufferNode, DemoTopicFillsTheBuffer) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<coder::Transition>("replay/demo_transitions", 10);
  ASSERT_TRUE(ros::service::waitForService("replay/stats", ros::Duration(20)));
  const std::uint64_t before = stats().demo_transitions;
  const std::uint64_t episodes_before = stats().demo_episodes;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20);
  while (pub.getNumSubscribers() == 0 && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_GT(pub.getNumSubscribers(), 0U);
  // Episode 1 is already stored (the test above): the played one is stored
  // as a new episode, not merged into it.
  for (std::uint32_t s = 0; s < 4; ++s) {
    pub.publish(transition(1, s, true));
  }
  coder::Transition not_demo = transition(8, 0, false);
  pub.publish(not_demo);  // refused: the topic is for demonstrations
  while (stats().demo_transitions < before + 4 && ros::WallTime::now() < deadline) {
    ros::WallDuration(0.05).sleep();
  }
  EXPECT_EQ(stats().demo_transitions, before + 4);
  EXPECT_EQ(stats().demo_episodes, episodes_before + 1);
  EXPECT_GE(stats().max_episode_id, 2U);
  EXPECT_EQ(stats().online_transitions, 2U);
}

}  // namespace

int main(int argc, char** argv) {
  return coder::rostest_util::runTests(argc, argv, "test_replay_buffer_node");
}
