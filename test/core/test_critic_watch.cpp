#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "coder/core/critic_watch.h"
#include "coder/core/error.h"

namespace coder {
namespace core {
namespace {

TEST(CriticWatch, StaysQuietWhileTheLossIsHealthy) {
  CriticWatch watch(100, 10.0);
  for (int u = 1; u <= 5000; ++u) {
    // Healthy runs: losses of a few units with the odd spike (max 9.5 seen).
    const double loss = (u % 97 == 0) ? 40.0 : 2.0 + std::sin(u * 0.1);
    EXPECT_EQ(watch.add(u, loss), "") << "update " << u;
  }
  EXPECT_FALSE(watch.alarmed());
  EXPECT_EQ(watch.firstAlarmUpdate(), -1);
}

TEST(CriticWatch, WarnsOnceWhenTheMeanRunsAwayNamingTheFigures) {
  CriticWatch watch(100, 10.0);
  int warnings = 0;
  std::string first;
  for (int u = 1; u <= 1000; ++u) {
    const std::string w = watch.add(u, u <= 200 ? 2.0 : 50.0);
    if (!w.empty()) {
      ++warnings;
      first = w;
    }
  }
  EXPECT_EQ(warnings, 1);
  EXPECT_TRUE(watch.alarmed());
  // (83 * 2 + 17 * 50) / 100 = 10.16 is the first mean above 10: update 217.
  EXPECT_EQ(watch.firstAlarmUpdate(), 217);
  EXPECT_NE(first.find("averaged 10.2 over the last 100 updates (to update 217)"),
            std::string::npos)
      << first;
  EXPECT_NE(first.find("sac.critic_loss_alarm 10"), std::string::npos) << first;
  EXPECT_NE(first.find("sac.critic_lr"), std::string::npos) << first;
  EXPECT_DOUBLE_EQ(watch.windowMean(), 50.0);
}

TEST(CriticWatch, WarnsAgainOnlyAfterRecoveringBelowHalfTheLimit) {
  CriticWatch watch(10, 10.0);
  int warnings = 0;
  auto feed = [&](int from, int to, double loss) {
    for (int u = from; u <= to; ++u) {
      warnings += watch.add(u, loss).empty() ? 0 : 1;
    }
  };
  feed(1, 20, 20.0);
  EXPECT_EQ(warnings, 1);
  feed(21, 40, 7.0);  // below the limit but above half of it: still alarmed
  EXPECT_TRUE(watch.alarmed());
  feed(41, 60, 20.0);
  EXPECT_EQ(warnings, 1);
  feed(61, 80, 1.0);  // recovered
  EXPECT_FALSE(watch.alarmed());
  feed(81, 100, 20.0);
  EXPECT_EQ(warnings, 2);
  EXPECT_EQ(watch.firstAlarmUpdate(), 1 + 9);
}

TEST(CriticWatch, WaitsForAFullWindowAndSkipsNonFiniteLosses) {
  CriticWatch watch(10, 10.0);
  for (int u = 1; u <= 9; ++u) {
    EXPECT_EQ(watch.add(u, 100.0), "");
  }
  EXPECT_EQ(watch.add(10, NAN), "");
  EXPECT_EQ(watch.add(11, INFINITY), "");
  EXPECT_DOUBLE_EQ(watch.windowMean(), 100.0);
  EXPECT_NE(watch.add(12, 100.0), "");
}

TEST(CriticWatch, ZeroLimitNeverWarns) {
  CriticWatch watch(5, 0.0);
  for (int u = 1; u <= 50; ++u) {
    EXPECT_EQ(watch.add(u, 1e6), "");
  }
  EXPECT_FALSE(watch.alarmed());
}

TEST(CriticWatch, RejectsABadWindowOrLimitNamingIt) {
  try {
    CriticWatch(0, 10.0);
    FAIL() << "window 0 accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("critic watch window: 0"), std::string::npos) << e.what();
  }
  for (const double bad : {-1.0, double(NAN), double(INFINITY)}) {
    try {
      CriticWatch(10, bad);
      FAIL() << "limit " << bad << " accepted";
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("critic loss limit"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace core
}  // namespace coder
