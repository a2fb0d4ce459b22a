#include <gtest/gtest.h>
#include <rosbag/bag.h>

#include <cstdlib>

#include "coder/core/error.h"
#include "coder/ros/demo_bag.h"
#include "coder/ros/replay_conversions.h"

namespace coder {
namespace bridge {
namespace {

core::Transition demo(std::uint32_t episode, std::uint32_t step, bool last) {
  core::Transition t;
  t.height = t.width = 8;
  t.obs.assign(t.imageBytes(), static_cast<std::uint8_t>(step));
  t.next_obs.assign(t.imageBytes(), static_cast<std::uint8_t>(step + 1));
  t.action = {0.5F, -0.5F, 0.0F, 1.0F};
  t.reward = last ? 1.0F : 0.0F;
  t.done = t.terminal = last;
  t.is_demo = true;
  t.episode_id = episode;
  t.step = step;
  return t;
}

class DemoBagTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/coder_bag_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }
  replay::ReplayOptions options(const std::string& sub) const {
    replay::ReplayOptions o;
    o.directory = dir_ + "/" + sub;
    o.height = o.width = 8;
    return o;
  }
  std::string dir_;
};

TEST_F(DemoBagTest, ExportedBagImportsIntoAnotherBuffer) {
  replay::ReplayBuffer source(options("a"));
  std::vector<core::Transition> all;
  for (std::uint32_t e = 1; e <= 3; ++e) {
    for (std::uint32_t s = 0; s < 4; ++s) {
      all.push_back(demo(e, s, s == 3));
    }
  }
  source.insert(all);
  core::Transition online = demo(9, 0, false);
  online.is_demo = false;
  source.insert({online});
  const std::string bag = dir_ + "/demos.bag";
  EXPECT_EQ(DemoBag::exportDemos(source, bag), 12U);

  replay::ReplayBuffer target(options("b"));
  EXPECT_EQ(DemoBag::importDemos(bag, &target), 12U);
  EXPECT_EQ(target.counts().demo_episodes, 3U);
  EXPECT_EQ(target.counts().online_transitions, 0U);
  const auto back = target.demos();
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(replay::ReplayBuffer::encode(back[i]), replay::ReplayBuffer::encode(all[i]));
  }
}

TEST_F(DemoBagTest, ImportedEpisodesNeverMergeWithStoredOnes) {
  replay::ReplayBuffer source(options("a"));
  for (std::uint32_t e = 1; e <= 2; ++e) {
    for (std::uint32_t s = 0; s < 3; ++s) {
      source.insert({demo(e, s, s == 2)});
    }
  }
  const std::string bag = dir_ + "/demos.bag";
  ASSERT_EQ(DemoBag::exportDemos(source, bag), 6U);
  // A buffer with demos of its own, ids 1 and 5: bag episode 1 becomes 6,
  // bag episode 2 becomes 7.
  replay::ReplayBuffer target(options("b"));
  target.insert({demo(1, 0, true), demo(5, 0, true)});
  EXPECT_EQ(DemoBag::importDemos(bag, &target), 6U);
  EXPECT_EQ(target.counts().demo_episodes, 4U);
  EXPECT_EQ(target.maxEpisodeId(), 7U);
  const auto back = target.demos();
  ASSERT_EQ(back.size(), 8U);
  EXPECT_EQ(back[2].episode_id, 6U);
  EXPECT_EQ(back[7].episode_id, 7U);
}

TEST_F(DemoBagTest, InvalidMessagesAreNamedAndTheirEpisodeIsNotStored) {
  const std::string bag = dir_ + "/bad.bag";
  {
    rosbag::Bag out(bag, rosbag::bagmode::Write);
    coder::Transition good = toMsg(demo(1, 0, true));
    out.write(DemoBag::kTopic, ros::Time(1), good);
    coder::Transition bad = toMsg(demo(2, 0, false));
    bad.action.dx = 3.0F;
    out.write(DemoBag::kTopic, ros::Time(2), bad);
  }
  replay::ReplayBuffer target(options("c"));
  try {
    DemoBag::importDemos(bag, &target);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(bag + ": message 1: action.dx: value 3"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(target.counts().demo_transitions, 1U);  // the complete first episode
  EXPECT_THROW(DemoBag::importDemos(dir_ + "/missing.bag", &target), Error);
}

}  // namespace
}  // namespace bridge
}  // namespace coder
