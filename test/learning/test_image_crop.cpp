#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

#include "coder/core/error.h"
#include "coder/learning/image_crop.h"

namespace coder {
namespace learning {
namespace {

// Every pixel encodes its own (channel, row, column) so a crop reveals its window.
std::vector<std::uint8_t> codedImages(int n, int c, int side) {
  std::vector<std::uint8_t> v(static_cast<std::size_t>(n) * c * side * side);
  std::size_t i = 0;
  for (int s = 0; s < n; ++s) {
    for (int ch = 0; ch < c; ++ch) {
      for (int y = 0; y < side; ++y) {
        for (int x = 0; x < side; ++x) {
          v[i++] = static_cast<std::uint8_t>((y * 7 + x * 3 + ch * 50 + s * 11) % 251);
        }
      }
    }
  }
  return v;
}

// Finds the (top, left) of `crop` inside sample s of `src`, or (-1, -1).
std::pair<int, int> locate(const std::vector<std::uint8_t>& src, const std::uint8_t* crop, int s,
                           int c, int side, int out) {
  for (int top = 0; top + out <= side; ++top) {
    for (int left = 0; left + out <= side; ++left) {
      std::vector<std::uint8_t> w(static_cast<std::size_t>(c) * out * out);
      ImageCrop::window(src.data() + static_cast<std::size_t>(s) * c * side * side, c, side, side,
                        out, top, left, w.data());
      if (std::equal(w.begin(), w.end(), crop)) {
        return {top, left};
      }
    }
  }
  return {-1, -1};
}

TEST(ImageCrop, RandomCropsAreSubWindowsIndependentPerSample) {
  const int n = 16, c = 6, side = 20, out = 14;
  const auto src = codedImages(n, c, side);
  std::vector<std::uint8_t> a(static_cast<std::size_t>(n) * c * out * out);
  std::vector<std::uint8_t> b(a.size());
  std::mt19937_64 rng(3);
  ImageCrop::random(src.data(), n, c, side, side, out, &rng, a.data());
  ImageCrop::random(src.data(), n, c, side, side, out, &rng, b.data());
  std::set<std::pair<int, int>> offsets;
  int differs_between_calls = 0;
  for (int s = 0; s < n; ++s) {
    const auto pa =
        locate(src, a.data() + static_cast<std::size_t>(s) * c * out * out, s, c, side, out);
    const auto pb =
        locate(src, b.data() + static_cast<std::size_t>(s) * c * out * out, s, c, side, out);
    ASSERT_NE(pa.first, -1) << "sample " << s << " is not a window of its image";
    ASSERT_NE(pb.first, -1) << "sample " << s << " is not a window of its image";
    offsets.insert(pa);
    differs_between_calls += pa != pb ? 1 : 0;
  }
  EXPECT_GT(offsets.size(), 8U) << "crops of different samples should differ";
  EXPECT_GT(differs_between_calls, 8) << "obs and next_obs crops should be independent";
}

TEST(ImageCrop, CenterCropIsDeterministicAndCentered) {
  const int c = 3, side = 10, out = 6;
  const auto src = codedImages(1, c, side);
  std::vector<std::uint8_t> a(static_cast<std::size_t>(c) * out * out);
  ImageCrop::center(src.data(), 1, c, side, side, out, a.data());
  EXPECT_EQ(locate(src, a.data(), 0, c, side, out), std::make_pair(2, 2));
}

TEST(ImageCrop, RejectsAWindowLargerThanTheImage) {
  std::vector<std::uint8_t> src(3 * 8 * 8), dst(3 * 9 * 9);
  EXPECT_THROW(ImageCrop::center(src.data(), 1, 3, 8, 8, 9, dst.data()), InvalidInput);
}

}  // namespace
}  // namespace learning
}  // namespace coder
