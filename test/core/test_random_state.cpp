#include <gtest/gtest.h>

#include <string>

#include "coder/core/error.h"
#include "coder/core/random_state.h"

namespace coder {
namespace core {
namespace {

TEST(RandomState, GoesOnWithTheSameNumbersAfterARoundTrip) {
  std::mt19937_64 rng(11);
  rng.discard(1000);
  std::mt19937_64 back = randomStateFromText(randomStateToText(rng), "test");
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(back(), rng()) << i;
  }
}

TEST(RandomState, NamesWhatIsNotAGeneratorState) {
  for (const std::string bad : {"", "1 2 x", "seven"}) {
    try {
      randomStateFromText(bad, "checkpoint.pt: crop_rng");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()),
                "checkpoint.pt: crop_rng is not the state of a random number generator");
    }
  }
}

}  // namespace
}  // namespace core
}  // namespace coder
