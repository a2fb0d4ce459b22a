#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <utility>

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

// The scripted grasp of pickup and move holds still with the block gripped
// for grasp_hold_steps steps after the closing step, then lifts; the block is
// held firmly enough to lift at once, so the expert succeeds for every hold.
TEST(XarmSim, TheExpertHoldsTheGraspForTheConfiguredStepsThenLifts) {
  const SimConfig config = SimConfig::load(kRoot + "/config/sim.yaml");
  for (const std::string task : {"pickup", "move"}) {
    for (int hold : {0, 1, 3}) {
      TaskConfig task_config = XarmSim::taskConfigFromPackage(kRoot, task);
      task_config.grasp_hold_steps = hold;
      XarmSim sim(config, task, task_config, kRoot, false);
      EXPECT_TRUE(sim.task().hasScriptedGrasp()) << task;
      const int episodes = 30;
      int successes = 0;
      for (int e = 0; e < episodes; ++e) {
        sim.reset(2000 + e);
        int closed_at = -1;
        int lifted_at = -1;
        SimStep step;
        bool success = false;
        while (!step.done) {
          const core::Action a = sim.expertAction();
          const int t = sim.stepsTaken();
          if (closed_at < 0 && a.gripper < 0.0F) {
            closed_at = t;
          }
          if (closed_at >= 0 && lifted_at < 0 && a.dz > 0.5F) {
            lifted_at = t;
          }
          step = sim.step(a);
          success = success || step.success;
        }
        successes += success ? 1 : 0;
        ASSERT_GE(closed_at, 0) << task << " hold " << hold << " seed " << 2000 + e;
        EXPECT_EQ(lifted_at, closed_at + hold + 1)
            << task << " hold " << hold << " seed " << 2000 + e;
      }
      std::printf("task %s, grasp hold %d: expert %d/%d\n", task.c_str(), hold, successes,
                  episodes);
      EXPECT_GE(successes, 29) << task << " hold " << hold;
    }
  }
}

TEST(XarmSim, TaskConfigFromPackageNamesTheValidTasksAndBadHolds) {
  EXPECT_THROW(XarmSim::taskConfigFromPackage(kRoot, "stack"), InvalidInput);
  EXPECT_EQ(XarmSim::taskConfigFromPackage(kRoot, "pickup").grasp_hold_steps, 3);
  const std::string path = ::testing::TempDir() + "bad_grasp_hold.yaml";
  std::ofstream(path) << "episode_length: 50\ngrasp_hold_steps: -1\n";
  try {
    TaskConfig::load(path);
    ADD_FAILURE() << "a negative hold was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("grasp_hold_steps"), std::string::npos) << e.what();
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

// The arm pressing down on the block with its fingers (closed, or open with
// one finger over the block) squeezes it against the table: the table holds
// it up, as a real one would, instead of the block sinking into it.
TEST(XarmSim, PressingOnTheBlockDoesNotPushItIntoTheTable) {
  auto sim = XarmSim::fromPackage(kRoot, "pickup", false);
  for (const auto& [gripper, offset] :
       {std::pair<float, double>{-1.0F, 0.0}, std::pair<float, double>{1.0F, 0.04}}) {
    sim->reset(7);
    const auto block = sim->goal();  // pickup's goal is the block
    const std::array<double, 3> above{block[0], block[1] + offset, 0.12};
    for (int i = 0; i < 30; ++i) {
      const auto tcp = sim->arm().tcp;
      auto axis = [&](int k) {
        return static_cast<float>(
            std::clamp((above[k] - tcp[k]) / sim->config().step_size, -1.0, 1.0));
      };
      sim->step(core::Action{axis(0), axis(1), axis(2), gripper});
    }
    double lowest = sim->goal()[2];
    for (int i = 0; i < 25; ++i) {
      sim->step(core::Action{0, 0, -1, gripper});
      lowest = std::min(lowest, sim->goal()[2]);
    }
    EXPECT_GT(lowest, block[2] - 0.004)
        << "gripper " << gripper << ": the block's centre went from " << block[2] << " m down to "
        << lowest << " m (TCP at " << sim->arm().tcp[2] << " m)";
  }
}

// A block left lying on the table, turned about the vertical, stays where it
// lies. With the table a box, MuJoCo 2.2's box-box collider now and then gave
// such a block (resting at near-zero penetration on the rigid table) a
// phantom contact as deep as a box is wide, and it flew off at several m/s:
// 12 of these 200 poses (one 52 m up), and a block a policy had pushed aside
// in a final evaluation of move.
TEST(XarmSim, ABlockLyingTurnedOnTheTableStaysThere) {
  auto sim = XarmSim::fromPackage(kRoot, "move", false);
  const mjModel* m = sim->mujoco().model();
  // The test places the block by hand, as a push would have left it.
  mjData* d = const_cast<mjData*>(sim->mujoco().data());
  const int block = mj_name2id(m, mjOBJ_BODY, "block");
  ASSERT_GE(block, 0);
  const int qpos = m->jnt_qposadr[m->body_jntadr[block]];
  const int qvel = m->jnt_dofadr[m->body_jntadr[block]];
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(0.25, 0.6), uy(-0.2, 0.2), uyaw(-M_PI, M_PI),
      utilt(-0.005, 0.005);
  int flown = 0;
  std::string first;
  for (int p = 0; p < 200; ++p) {
    sim->reset(static_cast<std::uint64_t>(p));
    const double x = ux(rng), y = uy(rng), yaw = uyaw(rng);
    std::array<double, 4> q{std::cos(yaw / 2), utilt(rng), utilt(rng), std::sin(yaw / 2)};
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    const std::array<double, 7> pose{x,           y,           0.0205,     q[0] / norm,
                                     q[1] / norm, q[2] / norm, q[3] / norm};
    std::copy(pose.begin(), pose.end(), d->qpos + qpos);
    std::fill(d->qvel + qvel, d->qvel + qvel + 6, 0.0);
    mj_forward(m, d);
    double highest = 0.0;
    for (int i = 0; i < 25; ++i) {  // 1 s with the arm parked above
      sim->step(core::Action{0, 0, 0, 1});
      highest = std::max(highest, d->xpos[3 * block + 2]);
    }
    const double moved = std::hypot(d->xpos[3 * block] - x, d->xpos[3 * block + 1] - y);
    if (highest > 0.045 || moved > 0.01) {
      if (flown++ == 0) {
        first = "pose " + std::to_string(p) + " (x " + std::to_string(x) + ", y " +
                std::to_string(y) + ", yaw " + std::to_string(yaw) + "): up to " +
                std::to_string(highest) + " m, " + std::to_string(moved) + " m away";
      }
    }
  }
  EXPECT_EQ(flown, 0) << "blocks left lying turned on the table moved by themselves; first: "
                      << first;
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

// Every task's scene records the revision this library builds; a model that
// records none (a scene of revision 2 or earlier) reads as 0.
TEST(XarmSim, EachSceneRecordsItsRevision) {
  for (const char* task : {"reach", "pickup", "move", "pull", "switch", "drawer"}) {
    const auto sim = XarmSim::fromPackage(kRoot, task, false);
    EXPECT_EQ(sceneRevisionOf(sim->mujoco().model()), kSceneRevision) << task;
  }
  const MujocoModel bare = MujocoModel::fromXmlString(
      "<mujoco><worldbody><geom type=\"sphere\" size=\"0.1\"/></worldbody></mujoco>");
  EXPECT_EQ(sceneRevisionOf(bare.model()), 0);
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

}  // namespace
}  // namespace sim
}  // namespace coder
