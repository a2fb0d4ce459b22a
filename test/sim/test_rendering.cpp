// Rendering through the GL backend the simulator library was built with
// (linked into test_sim on the default backend and into
// test_rendering_osmesa on OSMesa).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "coder/sim/xarm_sim.h"

namespace coder {
namespace sim {
namespace {

const std::string kRoot = CODER_SOURCE_DIR;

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
