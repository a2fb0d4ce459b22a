#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "coder/core/error.h"
#include "coder/sim/xarm_sim.h"

namespace coder {
namespace sim {
namespace {

const std::string kRoot = CODER_SOURCE_DIR;

struct Rates {
  int expert = 0;
  int random = 0;
};

// Success counts over `episodes` seeded episodes, physics only.
Rates successRates(const std::string& task, int episodes) {
  auto sim = XarmSim::fromPackage(kRoot, task, /*render=*/false);
  Rates rates;
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> u(-1.0F, 1.0F);
  for (int e = 0; e < episodes; ++e) {
    for (int pass = 0; pass < 2; ++pass) {
      sim->reset(1000 + e);
      SimStep step;
      bool success = false;
      while (!step.done) {
        step = sim->step(pass == 0 ? sim->expertAction()
                                   : core::Action{u(rng), u(rng), u(rng), u(rng)});
        success = success || step.success;
      }
      (pass == 0 ? rates.expert : rates.random) += success ? 1 : 0;
    }
  }
  return rates;
}

class PerTask : public ::testing::TestWithParam<std::string> {};

TEST_P(PerTask, ExpertSucceedsAndRandomRarelyDoes) {
  const int episodes = 50;
  const Rates r = successRates(GetParam(), episodes);
  std::printf("task %s: expert %d/%d, random %d/%d\n", GetParam().c_str(), r.expert, episodes,
              r.random, episodes);
  EXPECT_GE(r.expert, 48) << "expert must succeed in at least 95 % of episodes";
  EXPECT_LE(r.random, 5) << "a random policy must succeed in at most 10 % of episodes";
}

TEST_P(PerTask, SuccessIsNotDetectedAtTheStart) {
  auto sim = XarmSim::fromPackage(kRoot, GetParam(), false);
  for (int seed = 0; seed < 10; ++seed) {
    sim->reset(seed);
    // Standing still (gripper open) for a whole episode never succeeds.
    SimStep step;
    while (!step.done) {
      step = sim->step(core::Action{0, 0, 0, 1});
      EXPECT_FALSE(step.success) << "seed " << seed << " step " << sim->stepsTaken();
    }
    EXPECT_TRUE(step.timeout);
    EXPECT_EQ(sim->stepsTaken(), sim->task().config().episode_length);
  }
}

INSTANTIATE_TEST_SUITE_P(Tasks, PerTask,
                         ::testing::Values("reach", "pickup", "move", "pull", "switch", "drawer"));

TEST(XarmSim, SuccessPaysEveryStepAndEndsTheEpisodeOnlyWhenConfigured) {
  for (bool terminate : {false, true}) {
    SimConfig config = SimConfig::load(kRoot + "/config/sim.yaml");
    config.terminate_on_success = terminate;
    XarmSim sim(config, "reach", TaskConfig::load(kRoot + "/config/tasks/reach.yaml"), kRoot,
                false);
    sim.reset(4);
    SimStep step;
    int successes = 0;
    while (!step.done) {
      step = sim.step(sim.expertAction());
      successes += step.success ? 1 : 0;
      EXPECT_EQ(step.reward, step.success ? 1.0F : 0.0F);
    }
    if (terminate) {
      EXPECT_TRUE(step.terminal);
      EXPECT_EQ(successes, 1);
      EXPECT_LT(sim.stepsTaken(), 50);
    } else {
      EXPECT_FALSE(step.terminal);
      EXPECT_TRUE(step.timeout);
      EXPECT_EQ(sim.stepsTaken(), 50);
      EXPECT_GT(successes, 30) << "the expert stays at the block";
    }
  }
}

TEST(XarmSim, ActionMovesTheTcpAndTheTargetIsClampedToTheBox) {
  auto sim = XarmSim::fromPackage(kRoot, "reach", false);
  sim->reset(0);
  const auto start = sim->arm().tcp;
  sim->step(core::Action{1, 0, 0, 0});
  sim->step(core::Action{0, 0, 0, 0});
  const auto moved = sim->arm().tcp;
  EXPECT_NEAR(moved[0] - start[0], sim->config().step_size, 0.01);
  EXPECT_NEAR(moved[1], start[1], 0.01);
  for (int i = 0; i < 20; ++i) {
    sim->step(core::Action{1, -1, 1, 0});
  }
  const auto box_max = sim->config().box_max;
  const auto box_min = sim->config().box_min;
  EXPECT_DOUBLE_EQ(sim->target()[0], box_max[0]);
  EXPECT_DOUBLE_EQ(sim->target()[1], box_min[1]);
  EXPECT_DOUBLE_EQ(sim->target()[2], box_max[2]);
  EXPECT_NEAR(sim->arm().tcp[0], box_max[0], 0.01);
  EXPECT_NEAR(sim->arm().tcp[2], box_max[2], 0.01);
}

TEST(XarmSim, GripperCommandSetsTheAperture) {
  auto sim = XarmSim::fromPackage(kRoot, "reach", false);
  sim->reset(0);
  for (int i = 0; i < 5; ++i) {
    sim->step(core::Action{0, 0, 0, -1});
  }
  EXPECT_LT(sim->arm().aperture, 0.005);
  for (int i = 0; i < 5; ++i) {
    sim->step(core::Action{0, 0, 0, 1});
  }
  EXPECT_NEAR(sim->arm().aperture, 2 * sim->config().finger_open, 0.005);
}

TEST(XarmSim, BadActionsAreRejectedWithoutChangingState) {
  auto sim = XarmSim::fromPackage(kRoot, "reach", false);
  sim->reset(0);
  const auto target = sim->target();
  const int steps = sim->stepsTaken();
  EXPECT_THROW(sim->step(std::vector<float>{0.1F, 0.2F}), InvalidInput);
  EXPECT_THROW(sim->step(core::Action{std::numeric_limits<float>::quiet_NaN(), 0, 0, 0}),
               InvalidInput);
  EXPECT_THROW(sim->step(core::Action{0, std::numeric_limits<float>::infinity(), 0, 0}),
               InvalidInput);
  EXPECT_THROW(sim->step(core::Action{0, 0, 1.01F, 0}), InvalidInput);
  EXPECT_EQ(sim->target(), target);
  EXPECT_EQ(sim->stepsTaken(), steps);
}

TEST(XarmSim, UnknownTaskListsTheValidOnes) {
  try {
    XarmSim::fromPackage(kRoot, "stack", false);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "unknown task 'stack'; valid tasks: reach, pickup, move, pull, switch, drawer"),
              std::string::npos)
        << e.what();
  }
}

TEST(XarmSim, MissingModelFileIsNamed) {
  SimConfig config;
  config.urdf = "/nonexistent/arm.urdf";
  try {
    XarmSim sim(config, "reach", TaskConfig(), kRoot, false);
    FAIL();
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/arm.urdf"), std::string::npos);
  }
}

TEST(XarmSim, SameSeedAndActionsGiveTheSameState) {
  auto a = XarmSim::fromPackage(kRoot, "pickup", false);
  auto b = XarmSim::fromPackage(kRoot, "pickup", false);
  a->reset(7);
  b->reset(7);
  for (int i = 0; i < 10; ++i) {
    a->step(a->expertAction());
    b->step(b->expertAction());
  }
  EXPECT_EQ(a->jointPositions(), b->jointPositions());
  a->reset(8);
  b->reset(9);
  EXPECT_NE(a->goal(), b->goal());
}

// Rendering: one context for the suite (llvmpipe contexts are not free).
class Rendering : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { sim_ = XarmSim::fromPackage(kRoot, "pickup", true).release(); }
  static void TearDownTestSuite() { delete sim_; }
  static XarmSim* sim_;
};
XarmSim* Rendering::sim_ = nullptr;

std::size_t differingBytes(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                           std::size_t begin, std::size_t end) {
  std::size_t n = 0;
  for (std::size_t i = begin; i < end; ++i) {
    n += a[i] != b[i] ? 1 : 0;
  }
  return n;
}

TEST_F(Rendering, ImagesHaveTheLayoutAndChangeWhenTheArmMoves) {
  sim_->reset(3);
  const std::size_t side = static_cast<std::size_t>(sim_->config().image_size);
  const std::size_t half = 3 * side * side;
  const auto before = sim_->observation();
  ASSERT_EQ(before.size(), 2 * half);
  sim_->step(core::Action{0, 1, 0, 0});
  sim_->step(core::Action{0, 1, 0, 0});
  const auto after = sim_->observation();
  EXPECT_GT(differingBytes(before, after, 0, half), 100U) << "shoulder camera";
  EXPECT_GT(differingBytes(before, after, half, 2 * half), 100U) << "gripper camera";
}

TEST_F(Rendering, GripperCameraSeesTheBlockWhenAboveIt) {
  sim_->reset(5);
  // The expert's first phase ends with the gripper above the block.
  for (int i = 0; i < 8; ++i) {
    sim_->step(sim_->expertAction());
  }
  const auto& obs = sim_->observation();
  const std::size_t side = static_cast<std::size_t>(sim_->config().image_size);
  const std::size_t plane = side * side;
  // The block is the only strongly red thing in the scene.
  std::size_t red = 0;
  for (std::size_t i = 0; i < plane; ++i) {
    const int r = obs[3 * plane + i];
    const int g = obs[4 * plane + i];
    const int b = obs[5 * plane + i];
    red += (r > 120 && g < 60 && b < 60) ? 1 : 0;
  }
  EXPECT_GT(red, plane / 50) << "the block should fill a visible part of the gripper image";
}

TEST_F(Rendering, SameSeedAndActionsGiveBitIdenticalImages) {
  std::vector<std::vector<std::uint8_t>> runs;
  for (int run = 0; run < 2; ++run) {
    sim_->reset(11);
    std::vector<std::uint8_t> all = sim_->observation();
    for (int i = 0; i < 6; ++i) {
      sim_->step(sim_->expertAction());
      const auto& obs = sim_->observation();
      all.insert(all.end(), obs.begin(), obs.end());
    }
    runs.push_back(all);
  }
  EXPECT_EQ(runs[0], runs[1]);
}

}  // namespace
}  // namespace sim
}  // namespace coder
