#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "coder/core/action.h"
#include "coder/core/error.h"

namespace coder {
namespace core {
namespace {

std::string errorOf(const std::vector<float>& values) {
  try {
    Action::fromVector(values);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(Action, AcceptsValuesInRange) {
  const Action a = Action::fromVector({-1.0F, 0.5F, 1.0F, 0.0F});
  EXPECT_FLOAT_EQ(a.dx, -1.0F);
  EXPECT_FLOAT_EQ(a.dy, 0.5F);
  EXPECT_FLOAT_EQ(a.dz, 1.0F);
  EXPECT_FLOAT_EQ(a.gripper, 0.0F);
}

TEST(Action, RejectsWrongLength) {
  EXPECT_NE(errorOf({0.0F, 0.0F, 0.0F}).find("expected 4 values"), std::string::npos);
  EXPECT_NE(errorOf({0, 0, 0, 0, 0}).find("got 5"), std::string::npos);
}

TEST(Action, RejectsNanAndInfNamingTheField) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_NE(errorOf({0, nan, 0, 0}).find("action.dy: value is NaN"), std::string::npos);
  EXPECT_NE(errorOf({0, 0, 0, -inf}).find("action.gripper: value is infinite"), std::string::npos);
}

TEST(Action, RejectsOutOfRangeNamingTheField) {
  EXPECT_NE(errorOf({0, 0, 1.5F, 0}).find("action.dz: value 1.5 is outside [-1, 1]"),
            std::string::npos);
}

}  // namespace
}  // namespace core
}  // namespace coder
