// Bad actor and learner parameters: the node exits at start with status 1 and
// a message that names the parameter and what it accepts, before it waits for
// anything.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>

namespace {

struct Outcome {
  int status = -1;
  std::string output;
};

// Runs the node binary `binary` next to this test's (rosrun's search would
// follow the workspace's symlink in circles) under the name `name` with `args`.
Outcome runNode(const std::string& binary, const std::string& name, const std::string& args) {
  char self[4096] = {0};
  if (::readlink("/proc/self/exe", self, sizeof(self) - 1) <= 0) {
    return {};
  }
  const std::string dir = std::string(self).substr(0, std::string(self).rfind('/'));
  const std::string command =
      "timeout 60 " + dir + "/" + binary + " __name:=" + name + " " + args + " 2>&1";
  Outcome out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    return out;
  }
  char buffer[512];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) {
    out.output += buffer;
  }
  const int raw = ::pclose(pipe);
  out.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return out;
}

Outcome runActor(const std::string& name, const std::string& args) {
  return runNode("actor", name, args);
}

TEST(ActorParams, UnknownRewardSourceIsRefusedNamingTheValues) {
  const Outcome o = runActor("bad_reward", "_reward_source:=joystick");
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(o.output.find("parameter /bad_reward/reward_source: 'joystick' is not one of arm, "
                          "teleop"),
            std::string::npos)
      << o.output;
}

TEST(ActorParams, UnknownDemoSourceIsRefusedNamingTheValues) {
  const Outcome o = runActor("bad_demos", "_demo_source:=script");
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(
      o.output.find("parameter /bad_demos/demo_source: 'script' is not one of expert, teleop"),
      std::string::npos)
      << o.output;
}

TEST(ActorParams, MissingPolicyFileIsNamed) {
  const Outcome o = runActor("bad_policy", "_policy_file:=/nonexistent/coder_policy.pt");
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(o.output.find("/nonexistent/coder_policy.pt"), std::string::npos) << o.output;
}

TEST(ActorParams, ActorIndexOutsideTheActorsIsRefused) {
  const Outcome o = runActor("bad_index", "_actors:=2 _actor_index:=2");
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(o.output.find("/bad_index/actor_index (2) and /bad_index/actors (2): need 0 <= "
                          "actor_index < actors"),
            std::string::npos)
      << o.output;
}

TEST(LearnerParams, UnknownPrecisionIsRefusedNamingTheValues) {
  const Outcome o = runNode("learner", "bad_precision", "_precision:=fp16 _run_dir:=/tmp/coder_lp");
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(o.output.find("parameter /bad_precision/precision: 'fp16' is not one of fp32, bf16"),
            std::string::npos)
      << o.output;
}

TEST(LearnerParams, UpdatesPerStepOutOfRangeIsRefused) {
  const Outcome o =
      runNode("learner", "bad_updates", "_updates_per_step:=5000 _run_dir:=/tmp/coder_lp");
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(o.output.find("parameter /bad_updates/updates_per_step: 5000"), std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("is outside [0, 1000]"), std::string::npos) << o.output;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_actor_params");
  return RUN_ALL_TESTS();
}
