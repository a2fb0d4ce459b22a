// Faults in the training graph: with the learner killed the actor keeps
// acting; a restarted learner resumes from its checkpoint without repeating
// pre-training; the replay buffer lost nothing. With the replay buffer killed
// and restarted the actor retries its inserts and no acknowledged transition
// is lost.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <coder/EpisodeResult.h>
#include <coder/PolicyWeights.h>
#include <coder/ReplayStats.h>
#include <coder/Stats.h>
#include <coder/TrainingStats.h>

#include <unistd.h>

#include <cstdlib>
#include <functional>
#include <mutex>
#include <string>

#include "rostest_util.h"

namespace {

// Polled at 20 Hz: some conditions call a service (one connection per call).
bool waitFor(const std::function<bool()>& condition, double seconds) {
  return coder::rostest_util::waitFor(condition, seconds, 0.05);
}

class Graph {
 public:
  explicit Graph(ros::NodeHandle& nh)
      : policy_(nh.subscribe("learner/policy", 1, &Graph::onPolicy, this)),
        stats_(nh.subscribe("learner/stats", 100, &Graph::onStats, this)),
        episodes_(nh.subscribe("actor/episode", 100, &Graph::onEpisode, this)) {}

  std::uint64_t policyVersion() {
    std::lock_guard<std::mutex> lock(mutex_);
    return version_;
  }
  int trainingEpisodes() {
    std::lock_guard<std::mutex> lock(mutex_);
    return training_episodes_;
  }
  coder::TrainingStats lastStats() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_stats_;
  }
  // The first stats message received after forget(), and how many came.
  coder::TrainingStats firstStatsSinceForget() {
    std::lock_guard<std::mutex> lock(mutex_);
    return first_since_;
  }
  int statsSinceForget() {
    std::lock_guard<std::mutex> lock(mutex_);
    return stats_since_;
  }
  void forget() {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_since_ = 0;
    saw_pretraining_ = false;
  }
  bool sawPretrainingSinceForget() {
    std::lock_guard<std::mutex> lock(mutex_);
    return saw_pretraining_;
  }
  bool learnerConnected() const { return policy_.getNumPublishers() > 0; }

 private:
  void onPolicy(const coder::PolicyWeights::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    version_ = m->version;
  }
  void onStats(const coder::TrainingStats::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_stats_ = *m;
    if (stats_since_++ == 0) {
      first_since_ = *m;
    }
    saw_pretraining_ = saw_pretraining_ || m->phase == "pretraining";
  }
  void onEpisode(const coder::EpisodeResult::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!m->evaluation && m->policy_version >= 1) {
      ++training_episodes_;
    }
  }
  std::mutex mutex_;
  std::uint64_t version_ = 0;
  int training_episodes_ = 0;
  coder::TrainingStats last_stats_, first_since_;
  int stats_since_ = 0;
  bool saw_pretraining_ = false;
  ros::Subscriber policy_, stats_, episodes_;
};

coder::ReplayStats replayStats() {
  coder::Stats srv;
  EXPECT_TRUE(ros::service::call("replay/stats", srv)) << "replay/stats unavailable";
  return srv.response.stats;
}

void kill(const std::string& node) {
  ASSERT_EQ(std::system(("rosnode kill " + node + " > /dev/null").c_str()), 0)
      << "rosnode kill " << node;
}

// Starts the node again under its old name; it reads the same parameters.
// The node binaries sit next to this test's (rosrun's search would follow
// the workspace's symlink to the package root in circles).
void restart(const std::string& type) {
  char self[4096] = {0};
  ASSERT_GT(::readlink("/proc/self/exe", self, sizeof(self) - 1), 0);
  const std::string dir = std::string(self).substr(0, std::string(self).rfind('/'));
  ASSERT_EQ(std::system((dir + "/" + type + " __name:=" + type + " > /tmp/coder_rostest_faults_" +
                         type + ".log 2>&1 &")
                            .c_str()),
            0);
}

TEST(TrainFaults, LearnerAndReplayBufferRestartsLoseNothing) {
  ros::NodeHandle nh;
  Graph graph(nh);
  ASSERT_TRUE(ros::service::waitForService("replay/stats", ros::Duration(60)));
  // Training is under way and a checkpoint exists (every 20 updates).
  ASSERT_TRUE(waitFor(
      [&] {
        return graph.policyVersion() >= 1 && graph.lastStats().updates >= 40 &&
               graph.trainingEpisodes() >= 1;
      },
      180.0))
      << "the graph did not start training: policy " << graph.policyVersion() << ", updates "
      << graph.lastStats().updates;

  // 1. The learner dies: the actor keeps acting with its last policy.
  kill("/learner");
  ASSERT_TRUE(waitFor([&] { return !graph.learnerConnected(); }, 30.0));
  const coder::ReplayStats before_learner = replayStats();
  const int episodes_at_kill = graph.trainingEpisodes();
  ASSERT_TRUE(waitFor([&] { return graph.trainingEpisodes() >= episodes_at_kill + 1; }, 150.0))
      << "the actor stopped when the learner went away";

  // A restarted learner resumes from its checkpoint, without pre-training again.
  graph.forget();
  restart("learner");
  ASSERT_TRUE(waitFor([&] { return graph.statsSinceForget() >= 2; }, 120.0))
      << "no stats from the restarted learner";
  const coder::TrainingStats first = graph.firstStatsSinceForget();
  EXPECT_GE(first.updates, 20U) << "the restarted learner did not resume from its checkpoint";
  EXPECT_FALSE(graph.sawPretrainingSinceForget()) << "the restarted learner pre-trained again";
  const coder::ReplayStats after_learner = replayStats();
  EXPECT_EQ(after_learner.demo_transitions, before_learner.demo_transitions);
  EXPECT_GE(after_learner.online_transitions, before_learner.online_transitions);

  // 2. The replay buffer dies and comes back: acknowledged transitions are
  // all there, and the actor's inserts go through again.
  const coder::ReplayStats before_replay = replayStats();
  kill("/replay_buffer");
  // The old node must be gone before the new one starts (its services linger
  // in the master for a moment after the kill).
  ASSERT_TRUE(waitFor([] { return !ros::service::exists("replay/stats", false); }, 30.0));
  restart("replay_buffer");
  coder::Stats probe;
  ASSERT_TRUE(waitFor([&] { return ros::service::call("replay/stats", probe); }, 60.0))
      << "the restarted replay buffer did not come up";
  const coder::ReplayStats reloaded = replayStats();
  EXPECT_EQ(reloaded.demo_transitions, before_replay.demo_transitions);
  EXPECT_GE(reloaded.online_transitions, before_replay.online_transitions)
      << "acknowledged transitions were lost across the restart";
  ASSERT_TRUE(waitFor(
      [&] { return replayStats().online_transitions >= reloaded.online_transitions + 50; }, 120.0))
      << "the actor's inserts did not resume";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_train_faults");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  // Nodes this test started itself are not rostest's to stop.
  std::system("rosnode kill /learner /replay_buffer > /dev/null 2>&1");
  return rc;
}
