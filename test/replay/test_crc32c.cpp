#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "coder/replay/crc32c.h"

namespace coder {
namespace replay {
namespace {

TEST(Crc32c, MatchesTheStandardCheckValue) {
  const std::string check = "123456789";
  EXPECT_EQ(crc32c(check.data(), check.size()), 0xE3069283U);
  EXPECT_EQ(crc32cPortable(check.data(), check.size()), 0xE3069283U);
  EXPECT_EQ(crc32c(nullptr, 0), 0U);
}

TEST(Crc32c, HardwareAndPortablePathsAgreeOnEveryLengthAndAlignment) {
  std::mt19937 rng(7);
  std::vector<unsigned char> data(300);
  for (auto& b : data) {
    b = static_cast<unsigned char>(rng());
  }
  for (std::size_t offset = 0; offset < 8; ++offset) {
    for (std::size_t n = 0; n + offset <= data.size(); n += 13) {
      ASSERT_EQ(crc32c(data.data() + offset, n), crc32cPortable(data.data() + offset, n))
          << "offset " << offset << " length " << n;
    }
  }
}

TEST(Crc32c, RunningChecksumEqualsOneShot) {
  const std::string a = "coder replay ";
  const std::string b = "record payload";
  const std::string ab = a + b;
  EXPECT_EQ(crc32c(b.data(), b.size(), crc32c(a.data(), a.size())), crc32c(ab.data(), ab.size()));
}

TEST(Crc32c, DetectsASingleFlippedBit) {
  std::vector<unsigned char> data(1000, 0x5A);
  const auto before = crc32c(data.data(), data.size());
  data[517] ^= 0x04;
  EXPECT_NE(crc32c(data.data(), data.size()), before);
}

}  // namespace
}  // namespace replay
}  // namespace coder
