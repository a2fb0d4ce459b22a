#pragma once

// Small pixel tasks and configurations for the learning tests.

#include <random>
#include <vector>

#include "coder/core/batch.h"
#include "coder/core/coder_config.h"

namespace coder {
namespace learning {
using core::Batch;

namespace testing {

/// A small network on 2 cameras of 32 x 32 px, so that tests run in seconds.
inline core::CoderConfig tinyConfig(int seed = 0) {
  core::CoderConfig c;
  c.seed = seed;
  c.observation.image_size = 32;
  c.observation.crop_size = 28;
  c.encoder.conv_layers = 2;
  c.encoder.filters = 8;
  c.encoder.feature_dim = 16;
  c.actor.hidden_dim = 64;
  c.critic.hidden_dim = 64;
  c.sac.batch_size = 32;
  return c;
}

/// A 6 x side x side frame: a bright square at (row, col) on a dark background,
/// the same in both cameras; its colour depends on `tint`.
inline std::vector<std::uint8_t> dotFrame(int side, int row, int col, int tint = 0) {
  std::vector<std::uint8_t> v(static_cast<std::size_t>(6) * side * side, 20);
  for (int ch = 0; ch < 6; ++ch) {
    for (int y = row; y < row + 6 && y < side; ++y) {
      for (int x = col; x < col + 6 && x < side; ++x) {
        v[static_cast<std::size_t>(ch) * side * side + y * side + x] =
            static_cast<std::uint8_t>(ch % 3 == tint % 3 ? 250 : 120);
      }
    }
  }
  return v;
}

/// Left/right bandit: the dot is in the left or right half; the reward is 1
/// when the sign of dx points at it. Every step is terminal.
class DotBandit {
 public:
  explicit DotBandit(int side, unsigned seed = 1) : side_(side), rng_(seed) {}

  std::vector<std::uint8_t> frame(bool right) {
    std::uniform_int_distribution<int> row(4, side_ - 10);
    const int col = right ? side_ - 10 : 4;
    return dotFrame(side_, row(rng_), col);
  }

  Batch batch(int n) {
    Batch b;
    b.size = n;
    b.channels = 6;
    b.height = side_;
    b.width = side_;
    std::uniform_real_distribution<float> u(-1.0F, 1.0F);
    std::bernoulli_distribution coin(0.5);
    for (int i = 0; i < n; ++i) {
      const bool right = coin(rng_);
      const auto f = frame(right);
      b.obs.insert(b.obs.end(), f.begin(), f.end());
      b.next_obs.insert(b.next_obs.end(), f.begin(), f.end());
      const float dx = u(rng_);
      b.actions.insert(b.actions.end(), {dx, u(rng_), u(rng_), u(rng_)});
      b.rewards.push_back((dx > 0.0F) == right ? 1.0F : 0.0F);
      b.terminals.push_back(1);
    }
    return b;
  }

 private:
  int side_;
  std::mt19937 rng_;
};

}  // namespace testing
}  // namespace learning
}  // namespace coder
