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

// The node exited with status 1 and said `message`.
void expectRefused(const Outcome& o, const std::string& message) {
  EXPECT_EQ(o.status, 1) << o.output;
  EXPECT_NE(o.output.find(message), std::string::npos) << "expected: " << message << "\n"
                                                       << o.output;
}

TEST(ActorParams, UnknownRewardSourceIsRefusedNamingTheValues) {
  expectRefused(runNode("actor", "bad_reward", "_reward_source:=joystick"),
                "parameter /bad_reward/reward_source: 'joystick' is not one of arm, teleop");
}

TEST(ActorParams, UnknownDemoSourceIsRefusedNamingTheValues) {
  expectRefused(runNode("actor", "bad_demos", "_demo_source:=script"),
                "parameter /bad_demos/demo_source: 'script' is not one of expert, teleop");
}

TEST(ActorParams, MissingPolicyFileIsNamed) {
  expectRefused(runNode("actor", "bad_policy", "_policy_file:=/nonexistent/coder_policy.pt"),
                "/nonexistent/coder_policy.pt");
}

TEST(ActorParams, ActorIndexOutsideTheActorsIsRefused) {
  expectRefused(runNode("actor", "bad_index", "_actors:=2 _actor_index:=2"),
                "/bad_index/actor_index (2) and /bad_index/actors (2): need 0 <= actor_index < "
                "actors");
}

TEST(LearnerParams, UnknownPrecisionIsRefusedNamingTheValues) {
  expectRefused(runNode("learner", "bad_precision", "_precision:=fp16 _run_dir:=/tmp/coder_lp"),
                "parameter /bad_precision/precision: 'fp16' is not one of fp32, bf16, auto");
}

TEST(LearnerParams, UpdatesPerStepOutOfRangeIsRefused) {
  expectRefused(
      runNode("learner", "bad_updates", "_updates_per_step:=5000 _run_dir:=/tmp/coder_lp"),
      "parameter /bad_updates/updates_per_step: 5000 is outside [0, 1000]");
}

TEST(LearnerParams, DemoShareOutOfRangeIsRefused) {
  expectRefused(runNode("learner", "bad_share", "_demo_fraction:=1.5 _run_dir:=/tmp/coder_lp"),
                "parameter /bad_share/demo_fraction: 1.5 is outside [0, 1]");
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_actor_params");
  return RUN_ALL_TESTS();
}
