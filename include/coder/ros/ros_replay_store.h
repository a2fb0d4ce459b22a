#pragma once

#include <ros/ros.h>

#include <coder/Insert.h>
#include <coder/Sample.h>
#include <coder/Stats.h>

#include <string>
#include <vector>

#include "coder/core/transition_store.h"
#include "coder/ros/service_link.h"

namespace coder {
namespace bridge {

/// Blocks until every named service exists, logging while it waits.
/// @throws Error after `timeout_s` or when ROS shuts down.
void waitForNamedServices(const std::vector<std::string>& names, double timeout_s);

/// The replay_buffer node as the loop's TransitionStore, over persistent
/// service connections. Every call retries (with backoff, saying so) until
/// the node answers, so a restarted replay buffer loses nothing an actor
/// produced and stalls a learner instead of stopping it; an invalid
/// transition is an error, not a retry.
class RosReplayStore : public core::TransitionStore {
 public:
  /// @param retry_limit_s [s] how long a call is retried before it throws Error
  explicit RosReplayStore(double retry_limit_s = 600.0)
      : insert_("replay/insert", retry_limit_s),
        sample_("replay/sample", retry_limit_s),
        stats_("replay/stats", retry_limit_s) {}

  /// Blocks until the replay_buffer node's services are up (logging while it
  /// waits). @throws Error after `timeout_s`.
  static void waitForServices(double timeout_s);

  std::size_t insert(const std::vector<core::Transition>& transitions) override;
  core::Batch sample(std::size_t n, double demo_fraction, std::mt19937_64* rng) const override;
  core::Batch sampleDemoFrames(std::size_t n, std::mt19937_64* rng) const override;
  std::uint64_t demoEpisodes() const override;
  std::uint64_t demoTransitions() const override;
  std::uint64_t size() const override;
  std::uint32_t maxEpisodeId() const override;
  /// Transitions acknowledged by the buffer since it was created.
  std::uint64_t insertedTotal() const;

 private:
  coder::ReplayStats stats() const;

  ServiceLink<coder::Insert> insert_;
  mutable ServiceLink<coder::Sample> sample_;
  mutable ServiceLink<coder::Stats> stats_;
};

}  // namespace bridge
}  // namespace coder
