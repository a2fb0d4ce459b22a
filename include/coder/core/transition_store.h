#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "coder/core/batch.h"
#include "coder/core/transition.h"

namespace coder {
namespace core {

/// Where transitions go and batches come from: the replay buffer in-process,
/// or the replay_buffer node through its services.
class TransitionStore {
 public:
  virtual ~TransitionStore() = default;
  /// Returns once the transitions are stored (durably, for the replay buffer).
  virtual std::size_t insert(const std::vector<Transition>& transitions) = 0;
  /// `demo_fraction` < 0: the store's configured share.
  virtual Batch sample(std::size_t n, double demo_fraction, std::mt19937_64* rng) const = 0;
  virtual Batch sampleDemoFrames(std::size_t n, std::mt19937_64* rng) const = 0;
  virtual std::uint64_t demoEpisodes() const = 0;
  virtual std::uint64_t demoTransitions() const = 0;
  virtual std::uint64_t size() const = 0;
  /// The largest episode id among the stored transitions (0 when empty):
  /// new episodes take ids above it, so that an actor that restarts, or a
  /// second actor, never extends an episode already stored.
  virtual std::uint32_t maxEpisodeId() const = 0;
};

}  // namespace core
}  // namespace coder
