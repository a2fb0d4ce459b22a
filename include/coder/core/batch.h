#pragma once

#include <cstdint>
#include <vector>

namespace coder {
namespace core {

/// A batch of transitions as the replay buffer samples them: uncropped uint8
/// images (both cameras stacked on channels), batch-major arrays.
struct Batch {
  int size = 0;                         ///< transitions N
  int channels = 0;                     ///< per observation (3 per camera)
  int height = 0;                       ///< [px]
  int width = 0;                        ///< [px]
  std::vector<std::uint8_t> obs;        ///< N x channels x height x width
  std::vector<std::uint8_t> next_obs;   ///< same layout; may be empty for pre-training
  std::vector<float> actions;           ///< N x action_dim, each in [-1, 1]
  std::vector<float> rewards;           ///< N
  std::vector<std::uint8_t> terminals;  ///< N, 1 = no bootstrapping from next_obs
  std::vector<std::uint8_t> is_demo;    ///< N, 1 = demonstration (may be empty)
  /// N, 1 = from an episode that has earned a reward: a transition of it
  /// stored in the buffer paid more than 0, the task's success with a sparse
  /// reward (may be empty).
  std::vector<std::uint8_t> rewarded;

  std::size_t imageBytes() const {
    return static_cast<std::size_t>(channels) * static_cast<std::size_t>(height) *
           static_cast<std::size_t>(width);
  }
};

}  // namespace core
}  // namespace coder
