// End to end on the ROS graph: demonstrations are collected and stored as
// demos, pre-training runs and a policy reaches the actor, the actor's
// transitions reach the replay buffer, an evaluation with a learned policy
// is reported and its policy kept when it is the best so far, and
// learner/stats reports SAC metrics.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <coder/EpisodeResult.h>
#include <coder/PolicyWeights.h>
#include <coder/Stats.h>
#include <coder/TrainingStats.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>

#include "../ros/training_stats_fields.h"
#include "coder/core/atomic_file.h"
#include "coder/core/best_policy.h"
#include "coder/learning/policy.h"
#include "rostest_util.h"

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

// How many learner/stats messages of the training phase came, and the first
// message of any phase that broke the phase's rule (a metric the phase
// measures is NaN, or one it does not is not NaN). This node starts after
// the graph, usually once the 2 demos are in and pre-training is over, so
// the earlier phases are checked where they are heard and, always, by
// test_ros_messages (LearnerStats.*).
struct StatsSeen {
  std::mutex mutex;
  int training = 0;
  std::string first_violation;
};
StatsSeen g_stats;

void onStats(const coder::TrainingStats::ConstPtr& m) {
  using coder::stats_fields::contrastiveAllFinite;
  using coder::stats_fields::contrastiveAllNan;
  using coder::stats_fields::sacAllFinite;
  using coder::stats_fields::sacAllNan;
  const bool sac_nan = sacAllNan(*m);
  const bool sac_finite = sacAllFinite(*m);
  const bool contrastive_nan = contrastiveAllNan(*m);
  const bool contrastive_finite = contrastiveAllFinite(*m);
  bool ok = false;
  if (m->phase == "waiting_for_demos") {
    ok = sac_nan && contrastive_nan && m->updates == 0;
  } else if (m->phase == "pretraining") {
    ok = sac_nan && contrastive_finite && m->updates == 0;
  } else if (m->phase == "training") {
    ok = sac_finite && contrastive_nan && m->updates > 0 && std::isfinite(m->updates_per_second);
  }
  // The cloning term's share: NaN outside training and while the term is
  // off (sac.actor_bc_weight 0), a share of the batch when it is on.
  const float share = m->actor_bc_share;
  ok = ok && (std::isnan(share) || (m->phase == "training" && share >= 0.0F && share <= 1.0F));
  std::lock_guard<std::mutex> lock(g_stats.mutex);
  g_stats.training += m->phase == "training" ? 1 : 0;
  if (!ok && g_stats.first_violation.empty()) {
    std::ostringstream s;
    s << "phase '" << m->phase << "', updates " << m->updates << ", critic_loss " << m->critic_loss
      << ", max_target " << m->max_target << ", alpha " << m->alpha << ", policy_entropy "
      << m->policy_entropy << ", actor_bc_share " << m->actor_bc_share << ", contrastive_loss "
      << m->contrastive_loss;
    g_stats.first_violation = s.str();
  }
}

// Data rows of a CSV file whose header starts with `header`; -1 when the
// file is missing or has another header.
int csvRows(const std::string& path, const std::string& header) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line) || line.rfind(header, 0) != 0) {
    return -1;
  }
  int rows = 0;
  while (std::getline(in, line)) {
    rows += line.empty() ? 0 : 1;
  }
  return rows;
}

TEST(TrainGraph, DemosPretrainingPoliciesTransitionsAndEvaluations) {
  ros::NodeHandle nh;
  ros::Subscriber policy = nh.subscribe("learner/policy", 1, onPolicy);
  ros::Subscriber episodes = nh.subscribe("actor/episode", 100, onEpisode);
  ros::Subscriber stats_sub = nh.subscribe("learner/stats", 100, onStats);
  std::string run_dir;
  ASSERT_TRUE(nh.getParam("/learner/run_dir", run_dir));
  const std::string best_record = run_dir + "/best_policy.txt";
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(200);
  // Version 1 is the pre-trained policy; version 2 comes after 20 SAC updates.
  // The actor keeps the best evaluated policy once an evaluation has ended.
  while ((g_evaluations_with_policy < 1 || g_training_episodes < 2 || g_policy_version < 2 ||
          !std::ifstream(best_record).good()) &&
         ros::WallTime::now() < deadline) {
    ros::WallDuration(0.1).sleep();
  }
  EXPECT_GE(g_policy_version.load(), 2U) << "no policy after SAC updates from the learner";
  EXPECT_GE(g_evaluations_with_policy.load(), 1) << "no evaluation with a learned policy";
  EXPECT_GE(g_training_episodes.load(), 2) << "the actor did not act with a learned policy";
  coder::Stats stats;
  ASSERT_TRUE(ros::service::call("replay/stats", stats));
  EXPECT_EQ(stats.response.stats.demo_episodes, 2U);
  EXPECT_EQ(stats.response.stats.demo_transitions, 100U);  // 2 episodes of 50 steps
  EXPECT_GE(stats.response.stats.online_transitions, 100U);

  // The run directory holds the logs a person plots (scripts/plot_runs.py).
  EXPECT_GE(csvRows(run_dir + "/episodes.csv", "kind,index,success,return"),
            4);  // 2 demos + training
  EXPECT_GE(csvRows(run_dir + "/evals.csv", "after_episode,successes"), 1);
  EXPECT_GE(csvRows(run_dir + "/train.csv", "updates,critic_loss"), 1);
  EXPECT_GE(csvRows(run_dir + "/pretrain.csv", "iteration,loss"), 1);

  // ... and the best policy of the evaluations so far (1 episode each here),
  // a policy file an actor or coder_policy_act loads.
  ASSERT_TRUE(std::ifstream(best_record).good()) << "no " << best_record;
  const coder::core::BestPolicy best =
      coder::core::BestPolicy::fromText(coder::core::AtomicFile::read(best_record), best_record);
  EXPECT_EQ(best.episodes(), 1);
  EXPECT_GE(best.episode(), 1);
  EXPECT_GE(coder::learning::Policy::fromFile(run_dir + "/best_policy.pt").version(), 1U);

  // learner/stats: SAC metrics while training, and no phase's rule broken.
  std::lock_guard<std::mutex> lock(g_stats.mutex);
  EXPECT_GE(g_stats.training, 1) << "no learner/stats message of the training phase";
  EXPECT_EQ(g_stats.first_violation, "") << "a learner/stats message broke its phase's rule";
}

}  // namespace

int main(int argc, char** argv) {
  return coder::rostest_util::runTests(argc, argv, "test_train_graph");
}
