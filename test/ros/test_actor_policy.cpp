// The actor's hold on the policy it evaluates, and the best policy it keeps.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "../learning/tiny_task.h"
#include "coder/core/atomic_file.h"
#include "coder/core/error.h"
#include "coder/learning/policy.h"
#include "coder/learning/sac_agent.h"
#include "coder/learning/torch_runtime.h"
#include "coder/ros/actor_server.h"

namespace coder {
namespace bridge {
namespace {

std::vector<std::uint8_t> policyBytes(int seed, std::uint64_t version) {
  return learning::SacAgent(learning::testing::tinyConfig(seed)).exportPolicy(version);
}

class ActorPolicyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    learning::TorchRuntime::configure(1);
    char pattern[] = "/tmp/coder_actor_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }
  std::string dir_;
};

TEST_F(ActorPolicyTest, AnEvaluationPlaysOnePolicyAndTheNewestTakesOverAtTraining) {
  const auto v1 = policyBytes(1, 1);
  const auto v2 = policyBytes(2, 2);
  const auto v3 = policyBytes(3, 3);
  const auto obs = learning::testing::dotFrame(32, 4, 20);
  const auto first = learning::Policy::fromBytes(v1, "v1").act(obs);
  const auto newest = learning::Policy::fromBytes(v3, "v3").act(obs);
  ASSERT_NE(first, newest) << "the two policies must act differently for this test";

  PolicyAgent agent(7);
  EXPECT_EQ(agent.version(), 0U);
  agent.setPolicy(v1, 1, 100);
  EXPECT_EQ(agent.version(), 1U);  // outside an evaluation: at once
  EXPECT_EQ(agent.held().updates, 100U);
  EXPECT_EQ(agent.updates(), 100);
  EXPECT_EQ(agent.act(obs, true), first);
  agent.setPolicy(v2, 2, 200);
  agent.setPolicy(v3, 3, 300);
  // Still evaluating: every step plays the policy the evaluation began with.
  EXPECT_EQ(agent.version(), 1U);
  EXPECT_EQ(agent.held().bytes, v1);
  EXPECT_EQ(agent.act(obs, true), first);
  EXPECT_EQ(agent.held().updates, 100U);
  // The first training step takes the newest one that came meanwhile.
  agent.act(obs, false);
  EXPECT_EQ(agent.version(), 3U);
  EXPECT_EQ(agent.held().updates, 300U);
  EXPECT_EQ(agent.updates(), 300);
  EXPECT_EQ(agent.held().bytes, v3);
  EXPECT_EQ(agent.act(obs, true), newest);
}

TEST_F(ActorPolicyTest, BytesThatAreNotAPolicyAreRefusedAndThePolicyHeldStays) {
  PolicyAgent agent(7);
  const auto v1 = policyBytes(1, 1);
  agent.setPolicy(v1, 1, 10);
  try {
    agent.setPolicy({1, 2, 3, 4}, 2, 20);
    FAIL() << "four bytes were taken for a policy";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("learner/policy version 2"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(agent.version(), 1U);
  EXPECT_EQ(agent.held().bytes, v1);
  // Also while an evaluation holds the policy: nothing waits to replace it.
  agent.act(learning::testing::dotFrame(32, 0, 0), true);
  EXPECT_THROW(agent.setPolicy({9}, 3, 30), Error);
  agent.act(learning::testing::dotFrame(32, 0, 0), false);
  EXPECT_EQ(agent.version(), 1U);
}

TEST_F(ActorPolicyTest, TheBestPolicyIsKeptAcrossRestartsAndNeverReplacedByAWorseOne) {
  HeldPolicy p1{policyBytes(1, 1), 1, 100};
  HeldPolicy p2{policyBytes(2, 2), 2, 200};
  HeldPolicy p3{policyBytes(3, 3), 3, 300};
  {
    BestPolicyFile best(dir_);
    EXPECT_TRUE(best.warning().empty());
    EXPECT_TRUE(best.best().empty());
    // No policy yet (random actions): nothing to keep.
    EXPECT_FALSE(best.offer(10, HeldPolicy(), 3, 10));
    EXPECT_FALSE(std::ifstream(best.recordPath()).good());
    EXPECT_TRUE(best.offer(10, p1, 3, 10));
    EXPECT_FALSE(best.offer(20, p2, 2, 10));
    EXPECT_EQ(learning::Policy::fromFile(best.policyPath()).version(), 1U);
  }
  // A restarted actor reads the record: a worse policy still does not replace it.
  BestPolicyFile best(dir_);
  EXPECT_TRUE(best.warning().empty()) << best.warning();
  EXPECT_EQ(best.best().episode(), 10);
  EXPECT_EQ(best.best().updates(), 100);
  EXPECT_EQ(best.best().successes(), 3);
  EXPECT_FALSE(best.offer(30, p2, 2, 10));
  // A tie goes to the later policy.
  EXPECT_TRUE(best.offer(40, p3, 3, 10));
  EXPECT_EQ(learning::Policy::fromFile(best.policyPath()).version(), 3U);
  EXPECT_EQ(core::AtomicFile::read(best.recordPath()),
            "episode 40\nupdates 300\nsuccesses 3\nepisodes 10\n");
}

TEST_F(ActorPolicyTest, AnUnreadableRecordIsMovedAsideNotRemoved) {
  HeldPolicy p1{policyBytes(1, 1), 1, 100};
  {
    BestPolicyFile best(dir_);
    ASSERT_TRUE(best.offer(10, p1, 9, 10));
  }
  core::AtomicFile::write(dir_ + "/best_policy.txt", "episode ten\n");
  BestPolicyFile best(dir_);
  EXPECT_NE(best.warning().find(dir_ + "/best_policy.txt: line 1 is not '<key> <whole number>'"),
            std::string::npos)
      << best.warning();
  EXPECT_NE(best.warning().find("moved aside to *.unreadable"), std::string::npos)
      << best.warning();
  EXPECT_TRUE(best.best().empty());
  EXPECT_EQ(core::AtomicFile::read(dir_ + "/best_policy.txt.unreadable"), "episode ten\n");
  EXPECT_EQ(learning::Policy::fromFile(dir_ + "/best_policy.pt.unreadable").version(), 1U);
  // Kept anew: even a worse evaluation is the best of what is left.
  EXPECT_TRUE(best.offer(20, p1, 1, 10));

  // A record whose policy file is gone is not trusted either.
  ASSERT_EQ(std::remove(best.policyPath().c_str()), 0);
  BestPolicyFile orphan(dir_);
  EXPECT_NE(orphan.warning().find("best_policy.pt is missing"), std::string::npos)
      << orphan.warning();
  EXPECT_TRUE(orphan.best().empty());
  // The first record moved aside is still there beside the second.
  EXPECT_EQ(core::AtomicFile::read(dir_ + "/best_policy.txt.unreadable"), "episode ten\n");
  EXPECT_EQ(core::AtomicFile::read(dir_ + "/best_policy.txt.unreadable.2"),
            "episode 20\nupdates 100\nsuccesses 1\nepisodes 10\n");
}

}  // namespace
}  // namespace bridge
}  // namespace coder
