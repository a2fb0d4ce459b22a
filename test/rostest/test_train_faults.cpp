// Faults in the training graph: with the learner killed the actor keeps
// acting; a restarted learner resumes from its checkpoint without repeating
// pre-training; the replay buffer lost nothing. A learner that crashes
// (SIGKILL, between checkpoints) comes back from its last checkpoint and its
// train.csv does not log those updates twice. With the replay buffer killed
// and restarted the actor retries its inserts and no acknowledged transition
// is lost.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <coder/EpisodeResult.h>
#include <coder/PolicyWeights.h>
#include <coder/ReplayStats.h>
#include <coder/Stats.h>
#include <coder/TrainingStats.h>

#include <ros/master.h>
#include <ros/network.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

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

// The process id of a running node, asked of the node itself (its XML-RPC
// getPid); -1 when it cannot be found or does not answer.
int nodePid(const std::string& node) {
  XmlRpc::XmlRpcValue request, response, payload;
  request[0] = ros::this_node::getName();
  request[1] = node;
  std::string host;
  std::uint32_t port = 0;
  if (!ros::master::execute("lookupNode", request, response, payload, false) ||
      !ros::network::splitURI(static_cast<std::string>(payload), host, port)) {
    return -1;
  }
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue args, result;
  args[0] = ros::this_node::getName();
  if (!client.execute("getPid", args, result) ||
      result.getType() != XmlRpc::XmlRpcValue::TypeArray || result.size() < 3 ||
      static_cast<int>(result[0]) != 1) {
    return -1;
  }
  return static_cast<int>(result[2]);
}

// Whether process `pid` has ended (a zombie nobody reaped has, too).
bool processGone(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  if (!std::getline(in, stat)) {
    return true;
  }
  const std::size_t name_end = stat.rfind(')');
  return name_end != std::string::npos && stat.size() > name_end + 2 &&
         (stat[name_end + 2] == 'Z' || stat[name_end + 2] == 'X');
}

// A crash: SIGKILL, no shutdown handler runs, nothing is checkpointed, and
// the master is not told (subscribers keep trying the dead node's address
// until a new node takes its name).
void crash(const std::string& node) {
  const int pid = nodePid(node);
  ASSERT_GT(pid, 0) << "no process id for " << node;
  ASSERT_EQ(::kill(pid, SIGKILL), 0) << "kill -9 " << pid << " (" << node << ")";
  ASSERT_TRUE(waitFor([&] { return processGone(pid); }, 10.0)) << node << " outlived SIGKILL";
}

// The first column (updates) of the learner's train.csv.
std::vector<long> trainLogUpdates(const std::string& run_dir) {
  std::ifstream in(run_dir + "/train.csv");
  std::vector<long> updates;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    updates.push_back(std::stol(line.substr(0, line.find(','))));
  }
  return updates;
}

// Starts the node again under its old name; it reads the same parameters.
// The node binaries sit next to this test's (rosrun's search would follow
// the workspace's symlink to the package root in circles). Its output goes
// to restart_<type>.log in the run directory, which a failed run keeps.
void restart(const std::string& type) {
  char self[4096] = {0};
  ASSERT_GT(::readlink("/proc/self/exe", self, sizeof(self) - 1), 0);
  const std::string dir = std::string(self).substr(0, std::string(self).rfind('/'));
  std::string run_dir;
  ASSERT_TRUE(ros::param::get("~run_dir", run_dir)) << "the test needs ~run_dir";
  ASSERT_EQ(std::system((dir + "/" + type + " __name:=" + type + " > '" + run_dir + "/restart_" +
                         type + ".log' 2>&1 &")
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

  // 2. The learner crashes between checkpoints (every 20 updates; stats and
  // train.csv rows every 5) and comes back from the last one; the rows it
  // logged past it go, so each update count is logged once, in order.
  std::string run_dir;
  ASSERT_TRUE(ros::param::get("~run_dir", run_dir)) << "the test needs ~run_dir";
  ASSERT_TRUE(waitFor(
      [&] {
        const std::uint64_t n = graph.lastStats().updates;
        return n >= first.updates + 20 && n % 20 != 0;
      },
      120.0))
      << "the restarted learner did not train on: " << graph.lastStats().updates << " updates";
  const std::uint64_t at_crash = graph.lastStats().updates;
  crash("/learner");
  graph.forget();
  restart("learner");
  ASSERT_TRUE(waitFor([&] { return graph.statsSinceForget() >= 2; }, 120.0))
      << "no stats from the learner restarted after the crash";
  const coder::TrainingStats after_crash = graph.firstStatsSinceForget();
  EXPECT_GE(after_crash.updates + 20, at_crash)
      << "the learner came back from an older checkpoint than its last";
  EXPECT_FALSE(graph.sawPretrainingSinceForget()) << "the crashed learner pre-trained again";
  const std::vector<long> logged = trainLogUpdates(run_dir);
  ASSERT_FALSE(logged.empty()) << run_dir << "/train.csv has no rows";
  for (std::size_t i = 1; i < logged.size(); ++i) {
    ASSERT_LT(logged[i - 1], logged[i]) << "train.csv row " << i + 1 << " after row " << i
                                        << ": update counts logged twice or out of order";
  }

  // 3. The replay buffer dies and comes back: acknowledged transitions are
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
