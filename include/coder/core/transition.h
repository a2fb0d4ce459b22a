#pragma once

#include <cstdint>
#include <vector>

#include "coder/core/action.h"

namespace coder {
namespace core {

/// One environment step: both cameras stacked on channels (C x H x W uint8)
/// before and after the action.
struct Transition {
  int channels = 6;  ///< 3 per camera
  int height = 100;  ///< [px]
  int width = 100;   ///< [px]
  std::vector<std::uint8_t> obs;
  std::vector<std::uint8_t> next_obs;
  Action action;
  float reward = 0.0F;
  bool done = false;      ///< the episode ended here (terminal or time limit)
  bool terminal = false;  ///< the task ended it: no bootstrapping from next_obs
  bool is_demo = false;   ///< demonstration or human intervention; never evicted
  std::uint32_t episode_id = 0;
  std::uint32_t step = 0;  ///< index within the episode, from 0

  std::size_t imageBytes() const {
    return static_cast<std::size_t>(channels) * static_cast<std::size_t>(height) *
           static_cast<std::size_t>(width);
  }

  /// @throws InvalidInput naming the field: image sizes that do not match
  ///         channels x height x width (or `expected_*` when given, > 0),
  ///         NaN/inf or out-of-range action, non-finite reward, terminal
  ///         without done.
  void validate(int expected_channels = 0, int expected_height = 0, int expected_width = 0) const;
};

}  // namespace core
}  // namespace coder
