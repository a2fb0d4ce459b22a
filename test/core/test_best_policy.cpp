#include <gtest/gtest.h>

#include <string>

#include "coder/core/best_policy.h"
#include "coder/core/error.h"

namespace coder {
namespace core {
namespace {

TEST(BestPolicy, KeepsTheHighestRateAndTheLaterPolicyOnATie) {
  BestPolicy best;
  EXPECT_TRUE(best.empty());
  EXPECT_EQ(best.episode(), -1);
  // Switch seed 0's periodic evaluations (docs/RESULTS.md): 0, 6, 10, 4, 1,
  // 10, 10 of 10 after 10-70 episodes, then its final policy validated at 80.
  const int successes[] = {0, 6, 10, 4, 1, 10, 10, 7};
  const bool kept[] = {true, true, true, false, false, true, true, false};
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(best.offer(10 * (i + 1), 2000 * (i + 1), successes[i], 10), kept[i]) << i;
  }
  EXPECT_EQ(best.episode(), 70);
  EXPECT_EQ(best.updates(), 14000);
  EXPECT_EQ(best.successes(), 10);
  EXPECT_EQ(best.episodes(), 10);
}

TEST(BestPolicy, ComparesRatesAcrossEvaluationSizes) {
  BestPolicy best;
  best.offer(10, 100, 2, 3);                 // 0.667
  EXPECT_FALSE(best.offer(20, 200, 6, 10));  // 0.6
  EXPECT_TRUE(best.offer(30, 300, 4, 6));    // 0.667: a tie, the later wins
  EXPECT_EQ(best.episode(), 30);
  EXPECT_FALSE(best.offer(40, 400, 0, 1));
}

TEST(BestPolicy, RoundTripsThroughText) {
  BestPolicy best;
  EXPECT_EQ(best.toText(), "");
  EXPECT_TRUE(BestPolicy::fromText("", "best_policy.txt").empty());
  best.offer(60, 12000, 7, 10);
  const BestPolicy back = BestPolicy::fromText(best.toText(), "best_policy.txt");
  EXPECT_EQ(back.episode(), 60);
  EXPECT_EQ(back.updates(), 12000);
  EXPECT_EQ(back.successes(), 7);
  EXPECT_EQ(back.episodes(), 10);
}

TEST(BestPolicy, RefusesImpossibleEvaluations) {
  BestPolicy best;
  EXPECT_THROW(best.offer(10, 100, 1, 0), InvalidInput);
  EXPECT_THROW(best.offer(10, 100, 11, 10), InvalidInput);
  EXPECT_THROW(best.offer(10, 100, -1, 10), InvalidInput);
  EXPECT_THROW(best.offer(-1, 100, 1, 10), InvalidInput);
  EXPECT_THROW(best.offer(10, -5, 1, 10), InvalidInput);
  EXPECT_TRUE(best.empty());
  try {
    best.offer(10, 100, 11, 10);
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("11 of 10 successes"), std::string::npos) << e.what();
  }
}

TEST(BestPolicy, NamesTheFileAndLineOfABadRecord) {
  const std::string good = "episode 60\nupdates 12000\nsuccesses 7\nepisodes 10\n";
  const struct {
    std::string text;
    std::string message;
  } cases[] = {
      {"episode 60\nupdates x\n", "best_policy.txt: line 2 is not '<key> <whole number>'"},
      {"episode 60 61\n", "best_policy.txt: line 1 is not '<key> <whole number>'"},
      {good + "rate 1\n", "best_policy.txt: line 5: unknown key 'rate'"},
      {"episode 60\nupdates 12000\nsuccesses 7\n", "best_policy.txt: no 'episodes' line"},
      {"episode 60\nupdates 12000\nsuccesses 12\nepisodes 10\n",
       "best_policy.txt: best policy: an evaluation after episode 60"},
  };
  for (const auto& c : cases) {
    try {
      BestPolicy::fromText(c.text, "best_policy.txt");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace core
}  // namespace coder
