// End to end on the ROS graph: demonstrations are collected and stored as
// demos, pre-training runs and a policy reaches the actor, the actor's
// transitions reach the replay buffer, and an evaluation with a learned
// policy is reported.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <coder/EpisodeResult.h>
#include <coder/PolicyWeights.h>
#include <coder/Stats.h>

#include <atomic>

namespace {

std::atomic<std::uint64_t> g_policy_version{0};
std::atomic<int> g_evaluations_with_policy{0};
std::atomic<int> g_training_episodes{0};

void onPolicy(const coder::PolicyWeights::ConstPtr& msg) { g_policy_version = msg->version; }

void onEpisode(const coder::EpisodeResult::ConstPtr& msg) {
  if (msg->evaluation && msg->policy_version >= 1) {
    ++g_evaluations_with_policy;
  }
  if (!msg->evaluation && msg->policy_version >= 1) {
    ++g_training_episodes;
  }
}

TEST(TrainGraph, DemosPretrainingPoliciesTransitionsAndEvaluations) {
  ros::NodeHandle nh;
  ros::Subscriber policy = nh.subscribe("learner/policy", 1, onPolicy);
  ros::Subscriber episodes = nh.subscribe("actor/episode", 100, onEpisode);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(200);
  while ((g_evaluations_with_policy < 1 || g_training_episodes < 2) &&
         ros::WallTime::now() < deadline) {
    ros::WallDuration(0.1).sleep();
  }
  EXPECT_GE(g_policy_version.load(), 1U) << "no policy from the learner";
  EXPECT_GE(g_evaluations_with_policy.load(), 1) << "no evaluation with a learned policy";
  EXPECT_GE(g_training_episodes.load(), 2) << "the actor did not act with a learned policy";
  coder::Stats stats;
  ASSERT_TRUE(ros::service::call("replay/stats", stats));
  EXPECT_EQ(stats.response.stats.demo_episodes, 2U);
  EXPECT_EQ(stats.response.stats.demo_transitions, 100U);  // 2 episodes of 50 steps
  EXPECT_GE(stats.response.stats.online_transitions, 100U);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_train_graph");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
